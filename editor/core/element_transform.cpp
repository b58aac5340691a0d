// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/element_transform.hpp"

#include "core/element_store.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <type_traits>

namespace libfloor::editor {
namespace {

// Applies `f` to every plan point of an element (z stays).
template <typename F>
void forEachPoint(ElementValue& value, const F& f) {
    std::visit(
        [&](auto& e) {
            using T = std::decay_t<decltype(e)>;
            if constexpr (std::is_same_v<T, FloorPolygon> || std::is_same_v<T, Room>) {
                for (Vec2& p : e.points) p = f(p);
            } else if constexpr (std::is_same_v<T, Wall>) {
                e.start = f(e.start);
                e.end = f(e.end);
            } else if constexpr (std::is_same_v<T, PointOfInterest>) {
                e.position = f(e.position);
            } else if constexpr (std::is_same_v<T, Stair>) {
                for (StairQuad& q : e.quads) {
                    const Vec2 s = f(xy(q.start));
                    const Vec2 t = f(xy(q.end));
                    q.start = {s.x, s.y, q.start.z};
                    q.end = {t.x, t.y, q.end.z};
                }
            } else if constexpr (std::is_same_v<T, Elevator>) {
                for (Vec2& p : e.shaft) p = f(p);
            } else if constexpr (std::is_same_v<T, AccessPoint>) {
                if (e.position) {
                    const Vec2 p = f(xy(*e.position));
                    e.position = Vec3{p.x, p.y, e.position->z};
                }
            } else if constexpr (std::is_same_v<T, Beacon> || std::is_same_v<T, ReferenceMeasurement> ||
                                 std::is_same_v<T, GroundTruthPoint>) {
                const Vec2 p = f(xy(e.position));
                e.position = {p.x, p.y, e.position.z};
            } else if constexpr (std::is_same_v<T, ReferenceWalk>) {
                for (Waypoint& w : e.waypoints) w.position = f(w.position);
            }
        },
        value);
}

const Wall* wallOf(const Building& building, const std::string& openingId) {
    const auto placed = findElement(building, openingId);
    if (!placed) return nullptr;
    for (const Floor& floor : building.floors)
        for (const Wall& w : floor.walls)
            if (w.id == placed->parentId) return &w;
    return nullptr;
}

// Moved and turned coordinates are kept on a nanometre grid, so that a drag in many steps or a
// quarter turn does not leave float noise (7.000000000000002) in the file.
double onGrid(double value) { return std::round(value * 1e9) / 1e9; }
Vec2 onGrid(Vec2 p) { return {onGrid(p.x), onGrid(p.y)}; }

}  // namespace

ElementValue translated(const Building& building, const ElementValue& value, Vec2 delta) {
    ElementValue result = value;
    if (kindOf(value) == ElementKind::Door || kindOf(value) == ElementKind::Window) {
        const Wall* wall = wallOf(building, idOf(value));
        if (!wall) return result;
        const Vec2 along = wall->end - wall->start;
        const double wallLength = length(along);
        if (wallLength <= 0.0) return result;
        const double shift = dot(delta, along) / wallLength;
        std::visit(
            [&](auto& e) {
                using T = std::decay_t<decltype(e)>;
                if constexpr (std::is_same_v<T, Door> || std::is_same_v<T, Window>)
                    e.offset = onGrid(std::clamp(e.offset + shift, 0.0, std::max(0.0, wallLength - e.width)));
            },
            result);
        return result;
    }
    forEachPoint(result, [&](Vec2 p) { return onGrid(p + delta); });
    return result;
}

ElementValue rotated(const ElementValue& value, Vec2 centre, double degrees) {
    ElementValue result = value;
    const double radians = degrees * std::numbers::pi / 180.0;
    const double c = std::cos(radians);
    const double s = std::sin(radians);
    forEachPoint(result, [&](Vec2 p) {
        const Vec2 d = p - centre;
        return onGrid(Vec2{centre.x + c * d.x - s * d.y, centre.y + s * d.x + c * d.y});
    });
    return result;
}

std::vector<Vec2> outlinePoints(const Building& building, const ElementValue& value) {
    std::vector<Vec2> points;
    if (kindOf(value) == ElementKind::Door || kindOf(value) == ElementKind::Window) {
        const Wall* wall = wallOf(building, idOf(value));
        if (!wall) return points;
        const Vec2 along = wall->end - wall->start;
        const double wallLength = length(along);
        if (wallLength <= 0.0) return points;
        const Vec2 unit = along * (1.0 / wallLength);
        std::visit(
            [&](const auto& e) {
                using T = std::decay_t<decltype(e)>;
                if constexpr (std::is_same_v<T, Door> || std::is_same_v<T, Window>) {
                    points.push_back(wall->start + unit * e.offset);
                    points.push_back(wall->start + unit * (e.offset + e.width));
                }
            },
            value);
        return points;
    }
    ElementValue copy = value;
    forEachPoint(copy, [&](Vec2 p) {
        points.push_back(p);
        return p;
    });
    return points;
}

}  // namespace libfloor::editor
