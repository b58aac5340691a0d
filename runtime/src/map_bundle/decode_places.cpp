// SPDX-License-Identifier: Apache-2.0
#include "map_bundle/chunk_decoders.hpp"

namespace libfloor::rt::detail {

DecodeResult decodePlaces(std::span<const std::byte> payload, std::size_t floorCount, std::vector<BundlePlace>& out) {
    SectionedPayload p;
    if (auto r = p.open(payload, 3); !r.ok()) return r;
    std::vector<PlaceRecord> records;
    std::vector<PointRecord> points;
    if (auto r = p.records(0, "places", records); !r.ok()) return r;
    if (auto r = p.records(1, "outline points", points); !r.ok()) return r;
    std::vector<BundlePlace> result(records.size());
    std::uint32_t cursor = 0;
    for (std::size_t i = 0; i < records.size(); ++i) {
        const PlaceRecord& rec = records[i];
        BundlePlace& place = result[i];
        const std::string name = "place " + std::to_string(i);
        if (auto r = p.readString(rec.id, name + " id", place.id); !r.ok()) return r;
        if (auto r = p.readString(rec.name, name + " name", place.name); !r.ok()) return r;
        if (auto r = p.readString(rec.category, name + " category", place.category); !r.ok()) return r;
        if (rec.floor >= floorCount) return badFloor(name, rec.floor, floorCount);
        if (!allFinite({rec.x, rec.y, rec.z})) return decodeFailure(Status::InconsistentIndices, name + ": position is not finite");
        if (auto r = pointRun(points, cursor, rec.firstPoint, rec.pointCount, name, place.outline); !r.ok()) return r;
        place.isRoom = rec.isRoom != 0;
        place.floor = rec.floor;
        place.x = rec.x;
        place.y = rec.y;
        place.z = rec.z;
        place.walkable = (rec.flags & kPlaceWalkable) != 0;
        place.restricted = (rec.flags & kPlaceRestricted) != 0;
    }
    out = std::move(result);
    return {};
}

}  // namespace libfloor::rt::detail
