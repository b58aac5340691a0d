// SPDX-License-Identifier: GPL-3.0-or-later
#include "model_3d_chunk.hpp"

#include <libfloor/export/mesh_export.hpp>
#include <libfloor/geometry/building_mesh.hpp>
#include <libfloor/io/atomic_file.hpp>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <string>
#include <system_error>

namespace libfloor {

namespace {

// The exporter writes files only, so the GLB goes through a private temporary file; its name
// does not reach the bundle.
std::filesystem::path temporaryGlbPath() {
    static std::atomic<unsigned> counter{0};
    const auto ticks = std::chrono::steady_clock::now().time_since_epoch().count();
    std::error_code ec;
    std::filesystem::path dir = std::filesystem::temp_directory_path(ec);
    if (ec) dir = ".";
    return dir / ("libfloor-bundle-" + std::to_string(ticks) + "-" + std::to_string(counter++) + ".glb");
}

}  // namespace

std::vector<std::byte> model3dChunk(const Building& building, const BuildingGeometry& geometry,
                                    std::vector<Diagnostic>& diagnostics) {
    const BuildingMesh mesh = buildBuildingMesh(building, geometry);
    for (const Diagnostic& d : mesh.diagnostics) diagnostics.push_back(d);
    auto fail = [&](const std::string& message) {
        Diagnostic d;
        d.code = "model-3d-failed";
        d.elementId = building.id;
        d.message = "the 3D model could not be embedded: " + message;
        d.hint = "build without --with-glb, or fix the geometry the message names";
        diagnostics.push_back(std::move(d));
        return std::vector<std::byte>{};
    };
    const std::filesystem::path path = temporaryGlbPath();
    std::string error;
    if (!exportMesh(mesh, building, MeshFormat::Glb, path.string(), {}, &error)) return fail(error);
    const std::optional<std::string> bytes = readFile(path.string(), &error);
    std::error_code ec;
    std::filesystem::remove(path, ec);
    if (!bytes) return fail(error);
    std::vector<std::byte> out(bytes->size());
    for (std::size_t i = 0; i < bytes->size(); ++i) out[i] = static_cast<std::byte>((*bytes)[i]);
    return out;
}

}  // namespace libfloor
