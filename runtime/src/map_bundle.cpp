// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/map_bundle.hpp>

#include "map_bundle/chunk_decoders.hpp"

#include <cstring>
#include <tuple>

namespace libfloor::rt {

namespace {

constexpr std::uint32_t kKnownChunks[] = {kChunkMetadata,      kChunkDisplay,       kChunkNavMesh, kChunkNavGrid,
                                          kChunkAccessPoints,  kChunkWifiMesh,      kChunkWifiGrid, kChunkWifiSigmaMesh,
                                          kChunkWifiSigmaGrid, kChunkBeacons,       kChunkPlaces,  kChunkModel3d};

std::string chunkName(std::uint32_t id) { return "chunk " + std::string(fourccText(id).view()); }

}  // namespace

Status MapBundle::open(std::span<const std::byte> bytes) noexcept {
    *this = MapBundle{};
    // Decoded into a fresh object and moved in only when everything checked out, so a failed
    // open leaves an empty bundle behind.
    MapBundle result;
    auto fail = [this](Status status, std::string detail) {
        *this = MapBundle{};
        m_detail = std::move(detail);
        return status;
    };
    try {
        if (const Status status = result.m_reader.open(bytes); status != Status::Ok) return fail(status, result.m_reader.detail());
        const BundleReader& reader = result.m_reader;
        for (std::uint32_t id : kKnownChunks) {
            int seen = 0;
            for (const ChunkView& chunk : reader.chunks()) {
                if (chunk.id != id) continue;
                if (++seen > 1) return fail(Status::InconsistentIndices, chunkName(id) + ": appears more than once");
                const std::uint32_t known = id == kChunkNavGrid                                ? kNavGridLayoutVersion
                                            : id == kChunkWifiMesh || id == kChunkWifiGrid ? kPredictionLayoutVersion
                                                                                           : kChunkLayoutVersion;
                if (chunk.version > known)
                    return fail(Status::VersionTooNew, chunkName(id) + ": layout version " + std::to_string(chunk.version) +
                                                           " is newer than this reader's " + std::to_string(known));
            }
        }
        auto decoded = [&](std::uint32_t id, const detail::DecodeResult& r) -> Status {
            if (r.ok()) return Status::Ok;
            return fail(r.status, chunkName(id) + ": " + r.detail);
        };

        const ChunkView* meta = reader.find(kChunkMetadata);
        const ChunkView* mesh = reader.find(kChunkNavMesh);
        if (meta == nullptr) return fail(Status::MissingChunk, "the bundle has no META chunk");
        if (mesh == nullptr) return fail(Status::MissingChunk, "the bundle has no NMSH chunk");
        if (Status s = decoded(kChunkMetadata, detail::decodeMetadata(meta->payload, result.m_metadata)); s != Status::Ok) return s;
        const std::size_t floors = result.m_metadata.floors.size();

        if (const ChunkView* c = reader.find(kChunkDisplay))
            if (Status s = decoded(kChunkDisplay, detail::decodeDisplay(c->payload, floors, result.m_display)); s != Status::Ok) return s;
        if (Status s = decoded(kChunkNavMesh, detail::decodeNavMesh(mesh->payload, floors, result.m_navMesh, result.m_navElements));
            s != Status::Ok)
            return s;
        if (const ChunkView* c = reader.find(kChunkNavGrid)) {
            if (const Status s = parseNavGrid(c->payload, result.m_navGrid); s != Status::Ok)
                return fail(s, chunkName(kChunkNavGrid) + ": the grid's counts, offsets or edges are inconsistent (" +
                                   std::string(toString(s)) + ")");
            if (result.m_navGrid.header.floorCount != floors)
                return fail(Status::InconsistentIndices, chunkName(kChunkNavGrid) + ": grid has " +
                                                             std::to_string(result.m_navGrid.header.floorCount) +
                                                             " floors, the metadata " + std::to_string(floors));
            result.m_hasNavGrid = true;
        }
        if (const ChunkView* c = reader.find(kChunkAccessPoints))
            if (Status s = decoded(kChunkAccessPoints, detail::decodeAccessPoints(c->payload, floors, result.m_accessPoints));
                s != Status::Ok)
                return s;
        const auto apCount = static_cast<std::uint32_t>(result.m_accessPoints.size());
        if (const ChunkView* c = reader.find(kChunkWifiMesh)) {
            const auto points = static_cast<std::uint32_t>(result.m_navMesh.vertices.size());
            if (Status s = decoded(kChunkWifiMesh, detail::decodePredictions(c->payload, c->version, points, apCount, result.m_meshPredictions));
                s != Status::Ok)
                return s;
        }
        if (const ChunkView* c = reader.find(kChunkWifiGrid)) {
            if (!result.m_hasNavGrid) return fail(Status::MissingChunk, chunkName(kChunkWifiGrid) + ": grid predictions without an NGRD chunk");
            const auto points = static_cast<std::uint32_t>(result.m_navGrid.vertices.size());
            if (Status s = decoded(kChunkWifiGrid, detail::decodePredictions(c->payload, c->version, points, apCount, result.m_gridPredictions));
                s != Status::Ok)
                return s;
        }
        // σ belongs to the predictions it describes.
        for (const auto& [sigmaId, predictionsId, predictions] :
             {std::tuple{kChunkWifiSigmaMesh, kChunkWifiMesh, &result.m_meshPredictions},
              std::tuple{kChunkWifiSigmaGrid, kChunkWifiGrid, &result.m_gridPredictions}}) {
            const ChunkView* c = reader.find(sigmaId);
            if (c == nullptr) continue;
            if (reader.find(predictionsId) == nullptr)
                return fail(Status::MissingChunk, chunkName(sigmaId) + ": prediction sigma without a " +
                                                      std::string(fourccText(predictionsId).view()) + " chunk");
            if (Status s = decoded(sigmaId, detail::decodePredictionSigma(c->payload, *predictions)); s != Status::Ok) return s;
        }
        if (const ChunkView* c = reader.find(kChunkBeacons))
            if (Status s = decoded(kChunkBeacons, detail::decodeBeacons(c->payload, floors, result.m_beacons)); s != Status::Ok) return s;
        if (const ChunkView* c = reader.find(kChunkPlaces))
            if (Status s = decoded(kChunkPlaces, detail::decodePlaces(c->payload, floors, result.m_places)); s != Status::Ok) return s;
        if (const ChunkView* c = reader.find(kChunkModel3d)) {
            if (c->payload.size() < 12 || std::memcmp(c->payload.data(), "glTF", 4) != 0)
                return fail(Status::InconsistentIndices, chunkName(kChunkModel3d) + ": not a binary glTF (magic 'glTF' missing)");
            result.m_model3d = c->payload;
        }
        *this = std::move(result);
        return Status::Ok;
    } catch (...) {
        return fail(Status::IoError, "out of memory while decoding the bundle");
    }
}

int MapBundle::floorIndex(std::string_view idOrName) const noexcept {
    const auto& floors = m_metadata.floors;
    for (std::size_t i = 0; i < floors.size(); ++i)
        if (floors[i].id == idOrName) return static_cast<int>(i);
    for (std::size_t i = 0; i < floors.size(); ++i)
        if (floors[i].name == idOrName) return static_cast<int>(i);
    return -1;
}

}  // namespace libfloor::rt
