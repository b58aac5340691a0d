// SPDX-License-Identifier: GPL-3.0-or-later
#include "bundle_chunks.hpp"
#include "sectioned_payload_writer.hpp"

#include <cmath>

namespace libfloor {

namespace {

struct DisplayWriter {
    SectionedPayloadWriter payload;
    ByteWriter polygons, points, walls, openings;
    std::uint32_t polygonCount = 0, pointCount = 0, wallCount = 0, openingCount = 0;

    void polygon(std::uint16_t floor, std::uint8_t role, const std::vector<Vec2>& outline) {
        polygons.put(floor);
        polygons.put(role);
        polygons.put(std::uint8_t{0});
        polygons.put(pointCount);
        polygons.put(static_cast<std::uint32_t>(outline.size()));
        for (const Vec2& p : outline) {
            points.put(static_cast<float>(p.x));
            points.put(static_cast<float>(p.y));
        }
        pointCount += static_cast<std::uint32_t>(outline.size());
        ++polygonCount;
    }

    void opening(std::uint16_t floor, bool isDoor, Vec2 a, Vec2 b, const std::string& id) {
        openings.put(floor);
        openings.put(static_cast<std::uint8_t>(isDoor ? 1 : 0));
        openings.put(std::uint8_t{0});
        for (double v : {a.x, a.y, b.x, b.y}) openings.put(static_cast<float>(v));
        payload.putString(openings, id);
        ++openingCount;
    }
};

// The 2D outline of one stair quad: its centre line widened to both sides.
std::vector<Vec2> quadOutline(const StairQuad& quad) {
    const double dx = quad.end.x - quad.start.x;
    const double dy = quad.end.y - quad.start.y;
    const double length = std::hypot(dx, dy);
    if (!(length > 0.0)) return {};
    const double nx = -dy / length * quad.width / 2;
    const double ny = dx / length * quad.width / 2;
    return {{quad.start.x + nx, quad.start.y + ny}, {quad.start.x - nx, quad.start.y - ny},
            {quad.end.x - nx, quad.end.y - ny}, {quad.end.x + nx, quad.end.y + ny}};
}

// DisplayWall::kind: 0 blocks like a wall (walls, pillars), 1 railing or low wall (handrails,
// partial-height partitions), 2 glass partition (a partition of glass).
std::uint8_t displayKind(const Wall& wall) {
    switch (wall.kind) {
    case WallKind::Wall:
    case WallKind::Pillar: return 0;
    case WallKind::Handrail: return 1;
    case WallKind::Partition: return wall.material == WallMaterial::Glass ? 2 : 1;
    }
    return 0;
}

Vec2 alongWall(const Wall& wall, double distance) {
    const double dx = wall.end.x - wall.start.x;
    const double dy = wall.end.y - wall.start.y;
    const double length = std::hypot(dx, dy);
    if (!(length > 0.0)) return wall.start;
    return {wall.start.x + dx / length * distance, wall.start.y + dy / length * distance};
}

}  // namespace

std::vector<std::byte> displayChunk(const Building& building) {
    DisplayWriter w;
    for (std::size_t f = 0; f < building.floors.size(); ++f) {
        const Floor& floor = building.floors[f];
        const auto index = static_cast<std::uint16_t>(f);
        for (const FloorPolygon& polygon : floor.polygons) {
            const std::uint8_t role = polygon.role == PolygonRole::Remove ? 1 : polygon.outdoor ? 2 : 0;
            w.polygon(index, role, polygon.points);
        }
        for (const Stair& stair : building.stairs) {
            if (stair.lowerFloor != floor.id) continue;
            for (const StairQuad& quad : stair.quads)
                if (const auto outline = quadOutline(quad); !outline.empty()) w.polygon(index, 3, outline);
        }
        for (const Elevator& elevator : building.elevators)
            for (const std::string& served : elevator.floors)
                if (served == floor.id) w.polygon(index, 4, elevator.shaft);
        for (const Wall& wall : floor.walls) {
            w.walls.put(index);
            w.walls.put(static_cast<std::uint8_t>(wall.material));
            w.walls.put(displayKind(wall));
            for (double v : {wall.start.x, wall.start.y, wall.end.x, wall.end.y, wall.thickness}) w.walls.put(static_cast<float>(v));
            ++w.wallCount;
            for (const Door& door : wall.doors)
                w.opening(index, true, alongWall(wall, door.offset), alongWall(wall, door.offset + door.width), door.id);
            for (const Window& window : wall.windows)
                w.opening(index, false, alongWall(wall, window.offset), alongWall(wall, window.offset + window.width), window.id);
        }
    }
    w.payload.addSection(w.polygonCount, sizeof(rt::DisplayPolygonRecord), w.polygons);
    w.payload.addSection(w.pointCount, sizeof(rt::PointRecord), w.points);
    w.payload.addSection(w.wallCount, sizeof(rt::DisplayWallRecord), w.walls);
    w.payload.addSection(w.openingCount, sizeof(rt::DisplayOpeningRecord), w.openings);
    return w.payload.finish();
}

}  // namespace libfloor
