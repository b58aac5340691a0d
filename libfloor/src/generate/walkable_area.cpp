// SPDX-License-Identifier: GPL-3.0-or-later
#include <libfloor/generate/building_generator.hpp>

#include <algorithm>
#include <vector>

namespace libfloor {

namespace {

constexpr double kWallClearance = 0.3;  // a phone is held in front of the body, not inside a wall

// Even-odd rule; points on the boundary may go either way, which sampling does not notice.
bool insidePolygon(const std::vector<Vec2>& polygon, Vec2 p) {
    bool inside = false;
    for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
        const Vec2 a = polygon[i];
        const Vec2 b = polygon[j];
        if ((a.y > p.y) != (b.y > p.y)) {
            const double xCross = a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y);
            if (p.x < xCross) inside = !inside;
        }
    }
    return inside;
}

double distanceToSegment(Vec2 p, Vec2 a, Vec2 b) {
    const Vec2 ab = b - a;
    const double lengthSquared = dot(ab, ab);
    if (lengthSquared <= 0.0) return distance(p, a);
    const double t = std::clamp(dot(p - a, ab) / lengthSquared, 0.0, 1.0);
    return distance(p, a + ab * t);
}

}  // namespace

bool isSurveyWalkable(const Building& building, const Floor& floor, Vec2 position) {
    bool added = false;
    for (const FloorPolygon& polygon : floor.polygons) {
        if (polygon.points.size() < 3 || !insidePolygon(polygon.points, position)) continue;
        if (polygon.role == PolygonRole::Remove) return false;
        added = true;
    }
    if (!added) return false;
    for (const Elevator& elevator : building.elevators) {
        if (elevator.shaft.size() >= 3 && insidePolygon(elevator.shaft, position)) return false;
    }
    for (const Room& room : floor.rooms) {
        if (!room.walkable && room.points.size() >= 3 && insidePolygon(room.points, position)) return false;
    }
    for (const Wall& wall : floor.walls) {
        if (distanceToSegment(position, wall.start, wall.end) < kWallClearance) return false;
    }
    return true;
}

}  // namespace libfloor
