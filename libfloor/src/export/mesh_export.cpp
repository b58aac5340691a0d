// SPDX-License-Identifier: GPL-3.0-or-later
#include <libfloor/export/mesh_export.hpp>

#include "assimp_writer.hpp"
#include "export_scene.hpp"

#include <libfloor/io/atomic_file.hpp>

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace libfloor {
namespace {

std::string assimpFormatId(MeshFormat format) {
    switch (format) {
        case MeshFormat::Glb: return "glb2";
        case MeshFormat::Gltf: return "gltf2";
        case MeshFormat::Obj: return "obj";
    }
    return "glb2";
}

std::string lowerCase(std::string text) {
    std::transform(text.begin(), text.end(), text.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return text;
}

std::string withExtension(const std::string& path, const std::string& extension) {
    return std::filesystem::path(path).replace_extension(extension).string();
}

}  // namespace

std::string_view toString(MeshFormat format) {
    switch (format) {
        case MeshFormat::Glb: return "glb";
        case MeshFormat::Gltf: return "gltf";
        case MeshFormat::Obj: return "obj";
    }
    return "glb";
}

std::optional<MeshFormat> meshFormatFromPath(const std::string& path) {
    const std::string extension = lowerCase(std::filesystem::path(path).extension().string());
    if (extension == ".glb") return MeshFormat::Glb;
    if (extension == ".gltf") return MeshFormat::Gltf;
    if (extension == ".obj") return MeshFormat::Obj;
    return std::nullopt;
}

std::vector<std::string> meshExportFiles(MeshFormat format, const std::string& path) {
    switch (format) {
        case MeshFormat::Glb: return {path};
        case MeshFormat::Gltf: return {path, withExtension(path, ".bin")};
        case MeshFormat::Obj: return {path, withExtension(path, ".mtl")};
    }
    return {path};
}

bool exportMesh(const BuildingMesh& mesh, const Building& building, MeshFormat format,
                const std::string& path, const MeshExportOptions& options, std::string* error) {
    if (path.empty()) {
        if (error) *error = "no output path given for the mesh export";
        return false;
    }
    const auto scene = buildExportScene(mesh, building, options,
                                        format == MeshFormat::Obj ? ExportGrouping::PerElement : ExportGrouping::PerMaterial,
                                        error);
    if (!scene) return false;
    auto files = writeWithAssimp(*scene, assimpFormatId(format), path, error);
    if (!files) return false;

    // Only the files this format is documented to write may reach the disk.
    const std::vector<std::string> expected = meshExportFiles(format, path);
    for (const WrittenFile& file : *files) {
        if (std::find(expected.begin(), expected.end(), file.path) == expected.end()) {
            if (error) *error = "the " + std::string(toString(format)) + " exporter wanted to write the unexpected file '" +
                                file.path + "' for '" + path + "'";
            return false;
        }
    }
    // Side files (buffers, material libraries) first: the main file, which refers to them,
    // appears last, so a reader never finds a main file whose side files are missing.
    for (auto it = files->rbegin(); it != files->rend(); ++it) {
        if (!writeFileAtomically(it->path, it->bytes, error)) return false;
    }
    return true;
}

}  // namespace libfloor
