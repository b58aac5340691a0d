// SPDX-License-Identifier: GPL-3.0-or-later
#include "gui/snapping.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace libfloor::editor {
namespace {

bool ignored(const std::vector<std::string>& ignore, const std::string& id) {
    return std::find(ignore.begin(), ignore.end(), id) != ignore.end();
}

Vec2 nearestOnSegment(Vec2 p, Vec2 a, Vec2 b) {
    const Vec2 ab = b - a;
    const double len2 = dot(ab, ab);
    if (len2 <= 0.0) return a;
    const double t = std::clamp(dot(p - a, ab) / len2, 0.0, 1.0);
    return a + ab * t;
}

// Fine steps divide by a whole number (0.1 m → 10 per metre), so that 0.3 comes out as 0.3 and
// not 0.30000000000000004.
double onGrid(double value, double step) {
    if (step < 1.0) {
        const double perMetre = std::round(1.0 / step);
        return std::round(value * perMetre) / perMetre;
    }
    return std::round(value / step) * step;
}

}  // namespace

SnapResult snapPoint(const Building& building, const std::string& floorId, Vec2 raw, double tolerance,
                     const SnapSettings& settings, std::optional<Vec2> anchor, const std::vector<std::string>& ignore) {
    if (!settings.enabled) return {raw, SnapKind::None};
    const Floor* floor = findFloor(building, floorId);

    // Corners first: they are what walls should meet at.
    if (floor && settings.endpoints) {
        double best = tolerance;
        std::optional<Vec2> found;
        auto consider = [&](Vec2 p) {
            const double d = distance(p, raw);
            if (d <= best) {
                best = d;
                found = p;
            }
        };
        for (const Wall& wall : floor->walls)
            if (!ignored(ignore, wall.id)) {
                consider(wall.start);
                consider(wall.end);
            }
        for (const FloorPolygon& polygon : floor->polygons)
            if (!ignored(ignore, polygon.id))
                for (Vec2 p : polygon.points) consider(p);
        for (const Room& room : floor->rooms)
            if (!ignored(ignore, room.id))
                for (Vec2 p : room.points) consider(p);
        if (found) return {*found, SnapKind::Endpoint};
    }
    if (floor && settings.midpoints) {
        for (const Wall& wall : floor->walls) {
            const Vec2 mid = (wall.start + wall.end) * 0.5;
            if (!ignored(ignore, wall.id) && distance(mid, raw) <= tolerance) return {mid, SnapKind::Midpoint};
        }
    }
    Vec2 point = raw;
    SnapKind kind = SnapKind::None;
    if (anchor && settings.angles && distance(*anchor, raw) > 1e-9) {
        // Keep the length, round the direction to the angle step.
        const Vec2 d = raw - *anchor;
        const double step = settings.angleStep * std::numbers::pi / 180.0;
        const double angle = std::round(std::atan2(d.y, d.x) / step) * step;
        double len = length(d);
        if (settings.grid) len = std::max(settings.gridStep, onGrid(len, settings.gridStep));
        point = *anchor + Vec2{std::cos(angle), std::sin(angle)} * len;
        // Exact axes, so that horizontal and vertical walls stay exactly so.
        if (std::abs(point.x - anchor->x) < 1e-9) point.x = anchor->x;
        if (std::abs(point.y - anchor->y) < 1e-9) point.y = anchor->y;
        kind = SnapKind::Angle;
    } else if (settings.grid) {
        point = {onGrid(raw.x, settings.gridStep), onGrid(raw.y, settings.gridStep)};
        kind = SnapKind::Grid;
    }
    if (floor && settings.wallLines && kind != SnapKind::Angle) {
        for (const Wall& wall : floor->walls) {
            if (ignored(ignore, wall.id)) continue;
            const Vec2 on = nearestOnSegment(raw, wall.start, wall.end);
            if (distance(on, raw) <= tolerance * 0.6) return {on, SnapKind::WallLine};
        }
    }
    return {point, kind};
}

const char* toString(SnapKind kind) {
    switch (kind) {
    case SnapKind::Grid: return "grid";
    case SnapKind::Endpoint: return "endpoint";
    case SnapKind::Midpoint: return "midpoint";
    case SnapKind::WallLine: return "wall";
    case SnapKind::Angle: return "angle";
    case SnapKind::None: break;
    }
    return "free";
}

}  // namespace libfloor::editor
