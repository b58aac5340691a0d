// SPDX-License-Identifier: Apache-2.0
// floor-localize info --bundle B: what a map bundle holds, read the way the localizer reads it
// (libfloor::rt::MapBundle only). A damaged bundle exits 1 (4 for a newer
// format version) naming the status and the chunk.

#include "exit_code.hpp"

#include <libfloor_rt/bundle_reader.hpp>
#include <libfloor_rt/map_bundle.hpp>
#include <libfloor_rt/number_format.hpp>

#include <CLI/CLI.hpp>

#include <cstdio>
#include <cstring>
#include <memory>
#include <string>

namespace {

using libfloor::rt::tool::ExitCode;
using libfloor::rt::tool::exitCodeOf;

using namespace libfloor::rt;

struct InfoOptions {
    std::string bundle;
};

ExitCode runInfoCommand(const InfoOptions& options) {
    BundleFile file;
    if (const Status status = file.open(options.bundle); status != Status::Ok) {
        std::fprintf(stderr, "floor-localize info: cannot read %s: %s\n", options.bundle.c_str(), std::string(toString(status)).c_str());
        return exitCodeOf(status);
    }
    MapBundle bundle;
    if (const Status status = bundle.open(file.bytes()); status != Status::Ok) {
        std::fprintf(stderr, "floor-localize info: %s: %s: %s\n", options.bundle.c_str(), std::string(toString(status)).c_str(),
                     bundle.detail().c_str());
        return exitCodeOf(status);
    }
    const FileHeader& header = bundle.container().header();
    const BundleMetadata& meta = bundle.metadata();
    std::printf("bundle:          %s (%zu bytes, %s)\n", options.bundle.c_str(), file.bytes().size(),
                file.isMapped() ? "memory-mapped" : "read into memory");
    std::printf("format:          %u.%u, producer %.*s\n", header.versionMajor, header.versionMinor,
                static_cast<int>(strnlen(header.producer, sizeof header.producer)), header.producer);
    std::printf("building:        %s (%s)\n", meta.buildingId.c_str(), meta.buildingName.c_str());
    for (std::size_t f = 0; f < meta.floors.size(); ++f)
        std::printf("floor %zu:         %s (%s), elevation %.2f m, height %.2f m\n", f, meta.floors[f].id.c_str(),
                    meta.floors[f].name.c_str(), meta.floors[f].elevation, meta.floors[f].height);
    std::printf("chunks:         ");
    for (const ChunkView& chunk : bundle.container().chunks())
        std::printf(" %s=%zu", std::string(fourccText(chunk.id).view()).c_str(), chunk.payload.size());
    std::printf("\n");
    const NavMeshView& mesh = bundle.navMesh();
    std::printf("navigation mesh: %zu vertices, %zu triangles, %zu elements, %zu elevator stops\n", mesh.vertices.size(),
                mesh.triangles.size(), bundle.navElements().size(), mesh.elevatorStops.size());
    if (bundle.hasNavGrid())
        std::printf("navigation grid: %zu vertices, %zu edges, spacing %s m\n", bundle.navGrid().vertices.size(),
                    bundle.navGrid().neighbours.size() / 2, formatNumber(bundle.navGrid().spacing(), 2).c_str());
    else
        std::printf("navigation grid: none\n");
    std::size_t modelled = 0;
    for (const BundleAccessPoint& ap : bundle.accessPoints()) modelled += ap.model.empty() ? 0 : 1;
    std::printf("access points:   %zu (%zu with a model)\n", bundle.accessPoints().size(), modelled);
    std::printf("predictions:     %zu at mesh vertices, %zu at grid vertices, threshold %d dBm\n", bundle.meshPredictions().rssi.size(),
                bundle.gridPredictions().rssi.size(), static_cast<int>(bundle.meshPredictions().threshold));
    std::size_t rooms = 0;
    for (const BundlePlace& place : bundle.places()) rooms += place.isRoom ? 1 : 0;
    std::printf("beacons:         %zu\n", bundle.beacons().size());
    std::printf("places:          %zu rooms, %zu points of interest\n", rooms, bundle.places().size() - rooms);
    std::printf("display:         %zu polygons, %zu walls, %zu openings\n", bundle.display().polygons.size(),
                bundle.display().walls.size(), bundle.display().openings.size());
    std::printf("3D model:        %zu bytes\n", bundle.model3d().size());
    for (const auto& [key, value] : meta.buildParameters) std::printf("parameter:       %s = %s\n", key.c_str(), value.c_str());
    return ExitCode::Ok;
}

}  // namespace

void addInfoCommand(CLI::App& app) {
    auto options = std::make_shared<InfoOptions>();
    CLI::App* cmd = app.add_subcommand("info", "What a map bundle holds, as the localizer reads it");
    cmd->add_option("--bundle", options->bundle, "Map bundle (*.floorbundle)")->required()->check(CLI::ExistingFile);
    cmd->callback([options]() {
        const libfloor::rt::tool::ExitCode rc = runInfoCommand(*options);
        if (rc != libfloor::rt::tool::ExitCode::Ok) throw CLI::RuntimeError(libfloor::rt::tool::toInt(rc));
    });
}
