// SPDX-License-Identifier: GPL-3.0-or-later
#include "bundle_summary.hpp"

#include "command_error.hpp"
#include "output.hpp"

#include <libfloor/bundle/prediction_chunk.hpp>
#include <libfloor/io/number_format.hpp>

#include <libfloor_rt/bundle_format.hpp>
#include <libfloor_rt/map_bundle.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstring>
#include <fstream>

namespace libfloor::cli {

namespace {

struct BundleCounts {
    std::vector<std::pair<std::string, std::size_t>> rows;
};

BundleCounts countsOf(const rt::MapBundle& bundle) {
    const auto& mesh = bundle.navMesh();
    const auto& display = bundle.display();
    std::size_t modelled = 0;
    for (const rt::BundleAccessPoint& ap : bundle.accessPoints()) modelled += ap.model.empty() ? 0 : 1;
    std::size_t rooms = 0;
    for (const rt::BundlePlace& place : bundle.places()) rooms += place.isRoom ? 1 : 0;
    BundleCounts c;
    c.rows = {{"floors", bundle.metadata().floors.size()},
              {"meshVertices", mesh.vertices.size()},
              {"meshTriangles", mesh.triangles.size()},
              {"meshElements", bundle.navElements().size()},
              {"elevatorStops", mesh.elevatorStops.size()},
              {"gridVertices", bundle.hasNavGrid() ? bundle.navGrid().vertices.size() : 0},
              {"gridEdges", bundle.hasNavGrid() ? bundle.navGrid().neighbours.size() / 2 : 0},
              {"accessPoints", bundle.accessPoints().size()},
              {"modelledAccessPoints", modelled},
              {"meshPredictions", bundle.meshPredictions().rssi.size()},
              {"gridPredictions", bundle.gridPredictions().rssi.size()},
              {"beacons", bundle.beacons().size()},
              {"rooms", rooms},
              {"pointsOfInterest", bundle.places().size() - rooms},
              {"displayPolygons", display.polygons.size()},
              {"displayWalls", display.walls.size()},
              {"displayOpenings", display.openings.size()},
              {"model3dBytes", bundle.model3d().size()}};
    return c;
}

// Bytes of one prediction chunk by access point: what each costs the download.
struct PredictionBytes {
    std::string chunk;           // "WPMV"
    std::size_t chunkBytes = 0;  // the whole payload
    std::size_t valueBytes = 0;  // of it, the stored values (the rest: per-point arrays, header)
    double meanPerAccessPoint = 0.0;
    struct Top {
        std::string id;
        std::size_t bytes = 0;
        std::size_t values = 0;
    };
    std::vector<Top> largest;  // the five costliest, most bytes first (ties: table order)
};

std::vector<PredictionBytes> predictionBytesOf(const rt::MapBundle& bundle) {
    std::vector<PredictionBytes> out;
    for (const auto& [id, view] : {std::pair{rt::kChunkWifiMesh, &bundle.meshPredictions()},
                                   std::pair{rt::kChunkWifiGrid, &bundle.gridPredictions()}}) {
        const rt::ChunkView* chunk = bundle.container().find(id);
        if (chunk == nullptr || view->accessPointCount == 0) continue;
        PredictionBytes b;
        b.chunk = std::string(rt::fourccText(id).view());
        b.chunkBytes = chunk->payload.size();
        const std::vector<std::size_t> perAp = predictionBytesPerAccessPoint(*view);
        std::vector<std::size_t> values(perAp.size(), 0);
        for (std::uint16_t ap : view->accessPoint)
            if (ap < values.size()) ++values[ap];
        for (std::size_t bytes : perAp) b.valueBytes += bytes;
        b.meanPerAccessPoint = static_cast<double>(b.valueBytes) / static_cast<double>(perAp.size());
        std::vector<std::size_t> order(perAp.size());
        for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
        std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) { return perAp[x] > perAp[y]; });
        for (std::size_t i = 0; i < std::min<std::size_t>(5, order.size()); ++i) {
            const std::size_t ap = order[i];
            b.largest.push_back({ap < bundle.accessPoints().size() ? bundle.accessPoints()[ap].id : std::to_string(ap), perAp[ap],
                                 values[ap]});
        }
        out.push_back(std::move(b));
    }
    return out;
}

std::string producerOf(const rt::FileHeader& header) {
    return std::string(header.producer, strnlen(header.producer, sizeof header.producer));
}

}  // namespace

bool isBundleFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    char magic[sizeof rt::kBundleMagic] = {};
    if (!in.read(magic, sizeof magic)) return false;
    return std::memcmp(magic, rt::kBundleMagic, sizeof magic) == 0;
}

ExitCode describeBundle(const std::string& path, bool json, Streams& streams) {
    rt::BundleFile file;
    if (const rt::Status status = file.open(path); status != rt::Status::Ok)
        throw CommandFailure(ExitCode::IoError, "info: cannot read " + path + " (" + std::string(rt::toString(status)) + ")");
    rt::MapBundle bundle;
    if (const rt::Status status = bundle.open(file.bytes()); status != rt::Status::Ok) {
        const ExitCode code = status == rt::Status::VersionTooNew ? ExitCode::UnsupportedVersion : ExitCode::InvalidInput;
        throw CommandFailure(code, "info: " + path + " is a damaged bundle: " + std::string(rt::toString(status)) + ": " + bundle.detail());
    }
    const rt::FileHeader& header = bundle.container().header();
    const rt::BundleMetadata& meta = bundle.metadata();
    const BundleCounts counts = countsOf(bundle);
    const std::vector<PredictionBytes> predictionBytes = predictionBytesOf(bundle);
    const std::string version = std::to_string(header.versionMajor) + "." + std::to_string(header.versionMinor);

    if (json) {
        nlohmann::ordered_json report;
        report["file"] = path;
        report["kind"] = "bundle";
        report["formatVersion"] = version;
        report["producer"] = producerOf(header);
        report["bytes"] = file.bytes().size();
        report["building"] = {{"id", meta.buildingId}, {"name", meta.buildingName}};
        nlohmann::ordered_json floors = nlohmann::ordered_json::array();
        for (const rt::BundleFloor& floor : meta.floors)
            floors.push_back({{"id", floor.id}, {"name", floor.name}, {"elevation", floor.elevation}, {"height", floor.height}});
        report["floors"] = floors;
        nlohmann::ordered_json chunks = nlohmann::ordered_json::array();
        for (const rt::ChunkView& chunk : bundle.container().chunks())
            chunks.push_back({{"id", std::string(rt::fourccText(chunk.id).view())}, {"version", chunk.version}, {"bytes", chunk.payload.size()}});
        report["chunks"] = chunks;
        nlohmann::ordered_json c = nlohmann::ordered_json::object();
        for (const auto& [name, value] : counts.rows) c[name] = value;
        report["counts"] = c;
        nlohmann::ordered_json wifi = nlohmann::ordered_json::array();
        for (const PredictionBytes& b : predictionBytes) {
            nlohmann::ordered_json largest = nlohmann::ordered_json::array();
            for (const PredictionBytes::Top& t : b.largest) largest.push_back({{"id", t.id}, {"bytes", t.bytes}, {"values", t.values}});
            wifi.push_back({{"chunk", b.chunk},
                            {"bytes", b.chunkBytes},
                            {"valueBytes", b.valueBytes},
                            {"meanBytesPerAccessPoint", b.meanPerAccessPoint},
                            {"largest", largest}});
        }
        report["predictionBytes"] = wifi;
        nlohmann::ordered_json parameters = nlohmann::ordered_json::object();
        for (const auto& [key, value] : meta.buildParameters) parameters[key] = value;
        report["parameters"] = parameters;
        printJson(streams.out, report);
        return ExitCode::Ok;
    }
    std::ostream& out = streams.out;
    out << "file: " << path << '\n';
    out << "kind: bundle\n";
    out << "format: " << version << ", producer " << producerOf(header) << ", " << file.bytes().size() << " bytes\n";
    out << "building: " << meta.buildingId << " (" << meta.buildingName << ")\n";
    for (const rt::BundleFloor& floor : meta.floors)
        out << "  floor " << floor.id << " (" << floor.name << "): elevation " << formatNumber(floor.elevation) << " m, height "
            << formatNumber(floor.height) << " m\n";
    out << "chunks:\n";
    for (const rt::ChunkView& chunk : bundle.container().chunks())
        out << "  " << rt::fourccText(chunk.id).view() << "  v" << chunk.version << "  " << chunk.payload.size() << " bytes\n";
    for (const PredictionBytes& b : predictionBytes) {
        out << "prediction bytes (" << b.chunk << "): " << b.valueBytes << " of " << b.chunkBytes << " in values, "
            << libfloor::formatNumber(b.meanPerAccessPoint, 1)
            << " per access point on average; the largest:";
        for (const PredictionBytes::Top& t : b.largest) out << ' ' << t.id << ' ' << t.bytes << " (" << t.values << " values)";
        out << '\n';
    }
    out << "counts:\n";
    for (const auto& [name, value] : counts.rows) out << "  " << name << ": " << value << '\n';
    out << "build parameters:\n";
    for (const auto& [key, value] : meta.buildParameters) out << "  " << key << " = " << value << '\n';
    return ExitCode::Ok;
}

}  // namespace libfloor::cli
