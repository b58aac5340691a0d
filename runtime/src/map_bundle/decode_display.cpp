// SPDX-License-Identifier: Apache-2.0
#include "map_bundle/chunk_decoders.hpp"

namespace libfloor::rt::detail {

DecodeResult decodeDisplay(std::span<const std::byte> payload, std::size_t floorCount, BundleDisplay& out) {
    SectionedPayload p;
    if (auto r = p.open(payload, 5); !r.ok()) return r;
    std::vector<DisplayPolygonRecord> polygons;
    std::vector<PointRecord> points;
    std::vector<DisplayWallRecord> walls;
    std::vector<DisplayOpeningRecord> openings;
    if (auto r = p.records(0, "polygons", polygons); !r.ok()) return r;
    if (auto r = p.records(1, "polygon points", points); !r.ok()) return r;
    if (auto r = p.records(2, "walls", walls); !r.ok()) return r;
    if (auto r = p.records(3, "openings", openings); !r.ok()) return r;

    BundleDisplay result;
    result.polygons.resize(polygons.size());
    std::uint32_t cursor = 0;
    for (std::size_t i = 0; i < polygons.size(); ++i) {
        const DisplayPolygonRecord& rec = polygons[i];
        const std::string name = "polygon " + std::to_string(i);
        if (rec.floor >= floorCount) return badFloor(name, rec.floor, floorCount);
        if (rec.role > 4) return decodeFailure(Status::InconsistentIndices, name + ": unknown role " + std::to_string(rec.role));
        DisplayPolygon& polygon = result.polygons[i];
        polygon.floor = rec.floor;
        polygon.role = rec.role;
        if (auto r = pointRun(points, cursor, rec.firstPoint, rec.pointCount, name, polygon.points); !r.ok()) return r;
    }
    result.walls.resize(walls.size());
    for (std::size_t i = 0; i < walls.size(); ++i) {
        const DisplayWallRecord& rec = walls[i];
        const std::string name = "wall " + std::to_string(i);
        if (rec.floor >= floorCount) return badFloor(name, rec.floor, floorCount);
        if (!allFinite({rec.x0, rec.y0, rec.x1, rec.y1, rec.thickness}))
            return decodeFailure(Status::InconsistentIndices, name + ": coordinates are not finite");
        result.walls[i] = DisplayWall{.floor = rec.floor, .x0 = rec.x0, .y0 = rec.y0, .x1 = rec.x1, .y1 = rec.y1,
                                      .thickness = rec.thickness, .material = rec.material, .kind = rec.kind};
    }
    result.openings.resize(openings.size());
    for (std::size_t i = 0; i < openings.size(); ++i) {
        const DisplayOpeningRecord& rec = openings[i];
        const std::string name = "opening " + std::to_string(i);
        if (rec.floor >= floorCount) return badFloor(name, rec.floor, floorCount);
        if (!allFinite({rec.x0, rec.y0, rec.x1, rec.y1}))
            return decodeFailure(Status::InconsistentIndices, name + ": coordinates are not finite");
        DisplayOpening& opening = result.openings[i];
        opening = DisplayOpening{.floor = rec.floor, .isDoor = rec.isDoor != 0, .x0 = rec.x0, .y0 = rec.y0, .x1 = rec.x1, .y1 = rec.y1, .id = {}};
        if (auto r = p.readString(rec.id, name + " id", opening.id); !r.ok()) return r;
    }
    out = std::move(result);
    return {};
}

}  // namespace libfloor::rt::detail
