// SPDX-License-Identifier: Apache-2.0
#include "map_bundle/chunk_decoders.hpp"

namespace libfloor::rt::detail {

DecodeResult decodeMetadata(std::span<const std::byte> payload, BundleMetadata& out) {
    SectionedPayload p;
    if (auto r = p.open(payload, 4); !r.ok()) return r;
    std::vector<MetaBuildingRecord> building;
    std::vector<MetaFloorRecord> floors;
    std::vector<MetaParameterRecord> parameters;
    if (auto r = p.records(0, "building", building); !r.ok()) return r;
    if (auto r = p.records(1, "floors", floors); !r.ok()) return r;
    if (auto r = p.records(2, "build parameters", parameters); !r.ok()) return r;
    if (building.size() != 1)
        return decodeFailure(Status::InconsistentIndices, std::to_string(building.size()) + " building records, expected 1");
    if (floors.size() > 0xFFFF) return decodeFailure(Status::InconsistentIndices, "more than 65535 floors");

    const MetaBuildingRecord& b = building.front();
    BundleMetadata result;
    if (auto r = p.readString(b.id, "building id", result.buildingId); !r.ok()) return r;
    if (auto r = p.readString(b.name, "building name", result.buildingName); !r.ok()) return r;
    result.northAngleDeg = b.northAngleDeg;
    result.groundAltitude = b.groundAltitude;
    if (b.hasGeoOrigin > 1) return decodeFailure(Status::InconsistentIndices, "geo-origin flag " + std::to_string(b.hasGeoOrigin));
    if (b.hasGeoOrigin == 1) {
        result.geoOrigin = BundleGeoOrigin{.latitude = b.latitude,
                                           .longitude = b.longitude,
                                           .rotationDeg = b.rotationDeg,
                                           .altitude = b.altitude,
                                           .localX = b.localX,
                                           .localY = b.localY,
                                           .localZ = b.localZ};
    }
    result.floors.resize(floors.size());
    for (std::size_t i = 0; i < floors.size(); ++i) {
        const std::string name = "floor " + std::to_string(i);
        if (auto r = p.readString(floors[i].id, name + " id", result.floors[i].id); !r.ok()) return r;
        if (auto r = p.readString(floors[i].name, name + " name", result.floors[i].name); !r.ok()) return r;
        if (!allFinite({floors[i].elevation, floors[i].height}))
            return decodeFailure(Status::InconsistentIndices, name + ": elevation or height is not finite");
        result.floors[i].elevation = floors[i].elevation;
        result.floors[i].height = floors[i].height;
    }
    result.buildParameters.resize(parameters.size());
    for (std::size_t i = 0; i < parameters.size(); ++i) {
        const std::string name = "build parameter " + std::to_string(i);
        if (auto r = p.readString(parameters[i].key, name + " key", result.buildParameters[i].first); !r.ok()) return r;
        if (auto r = p.readString(parameters[i].value, name + " value", result.buildParameters[i].second); !r.ok()) return r;
    }
    out = std::move(result);
    return {};
}

DecodeResult pointRun(std::span<const PointRecord> points, std::uint32_t& cursor, std::uint32_t first, std::uint32_t count,
                      const std::string& what, std::vector<std::pair<float, float>>& out) {
    if (first != cursor || count > points.size() - cursor)
        return decodeFailure(Status::InconsistentIndices, what + ": points [" + std::to_string(first) + ", +" + std::to_string(count) +
                                                              ") do not continue at " + std::to_string(cursor) + " within " +
                                                              std::to_string(points.size()) + " points");
    out.clear();
    out.reserve(count);
    for (std::uint32_t i = 0; i < count; ++i) {
        const PointRecord& pt = points[first + i];
        if (!std::isfinite(pt.x) || !std::isfinite(pt.y))
            return decodeFailure(Status::InconsistentIndices, what + ": point " + std::to_string(i) + " is not finite");
        out.emplace_back(pt.x, pt.y);
    }
    cursor += count;
    return {};
}

}  // namespace libfloor::rt::detail
