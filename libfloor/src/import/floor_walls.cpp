// SPDX-License-Identifier: GPL-3.0-or-later
#include "floor_walls.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <set>

namespace libfloor::geojson {

namespace {

constexpr double kOnSegment = 1e-3;   // m: a vertex this close to a segment splits it
constexpr double kMinPiece = 0.02;    // m: shorter pieces are slivers between near-equal vertices
constexpr double kKeyGrid = 1e-4;     // m: endpoints equal on this grid are the same point
constexpr double kMinDoorWidth = 0.05;

std::array<long long, 2> keyOf(Vec2 p) { return {std::llround(p.x / kKeyGrid), std::llround(p.y / kKeyGrid)}; }

// Along-segment parameters (0 < t < length) where another segment's end lies on it.
std::vector<double> splitParameters(const WallSegment& segment, const std::vector<Vec2>& ends) {
    const Vec2 d = segment.end - segment.start;
    const double len = length(d);
    const Vec2 u = d * (1.0 / len);
    const double minX = std::min(segment.start.x, segment.end.x) - kOnSegment;
    const double maxX = std::max(segment.start.x, segment.end.x) + kOnSegment;
    const double minY = std::min(segment.start.y, segment.end.y) - kOnSegment;
    const double maxY = std::max(segment.start.y, segment.end.y) + kOnSegment;
    std::vector<double> ts;
    for (const Vec2 v : ends) {
        if (v.x < minX || v.x > maxX || v.y < minY || v.y > maxY) continue;
        const Vec2 r = v - segment.start;
        const double t = dot(r, u);
        if (t <= kMinPiece || t >= len - kMinPiece) continue;
        if (std::abs(cross(u, r)) > kOnSegment) continue;
        ts.push_back(t);
    }
    std::sort(ts.begin(), ts.end());
    std::vector<double> kept;
    for (const double t : ts) {
        if (kept.empty() || t - kept.back() >= kMinPiece) kept.push_back(t);
    }
    return kept;
}

}  // namespace

void addWalls(const std::vector<WallSegment>& segments, double thickness, Floor& floor) {
    std::vector<Vec2> ends;
    ends.reserve(segments.size() * 2);
    for (const WallSegment& s : segments) {
        ends.push_back(s.start);
        ends.push_back(s.end);
    }
    std::set<std::array<long long, 4>> seen;
    int number = 0;
    for (const WallSegment& segment : segments) {
        if (distance(segment.start, segment.end) < kMinPiece) continue;
        const Vec2 u = (segment.end - segment.start) * (1.0 / distance(segment.start, segment.end));
        std::vector<Vec2> cuts{segment.start};
        for (const double t : splitParameters(segment, ends)) cuts.push_back(segment.start + u * t);
        cuts.push_back(segment.end);
        for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
            const Vec2 a = cuts[i];
            const Vec2 b = cuts[i + 1];
            if (distance(a, b) < kMinPiece) continue;
            const auto ka = keyOf(a);
            const auto kb = keyOf(b);
            const bool forward = ka <= kb;
            const std::array<long long, 4> key = forward ? std::array{ka[0], ka[1], kb[0], kb[1]}
                                                         : std::array{kb[0], kb[1], ka[0], ka[1]};
            if (!seen.insert(key).second) continue;
            Wall wall;
            wall.id = floor.id + "-wall-" + std::to_string(++number);
            wall.start = a;
            wall.end = b;
            wall.thickness = thickness;
            wall.material = segment.material;
            floor.walls.push_back(std::move(wall));
        }
    }
}

DoorPlacement placeDoor(Floor& floor, Vec2 a, Vec2 b, Door door, double tolerance) {
    DoorPlacement placement;
    const double openingLength = distance(a, b);
    if (openingLength < kMinDoorWidth) {
        placement.problem = "the opening is shorter than 5 cm";
        return placement;
    }
    Wall* best = nullptr;
    double bestOverlap = 0.0;
    double bestOffset = 0.0;
    double bestDistance = 0.0;
    for (Wall& wall : floor.walls) {
        const double len = distance(wall.start, wall.end);
        const Vec2 u = (wall.end - wall.start) * (1.0 / len);
        const double offWall = std::max(std::abs(cross(u, a - wall.start)), std::abs(cross(u, b - wall.start)));
        if (offWall > tolerance) continue;
        const double ta = dot(a - wall.start, u);
        const double tb = dot(b - wall.start, u);
        const double lo = std::max(0.0, std::min(ta, tb));
        const double hi = std::min(len, std::max(ta, tb));
        const double overlap = hi - lo;
        if (overlap < kMinDoorWidth) continue;
        // The most overlap wins; among equal ones (within a millimetre) the closest line.
        if (best && (overlap < bestOverlap - 1e-3 || (overlap <= bestOverlap + 1e-3 && offWall >= bestDistance))) continue;
        best = &wall;
        bestOverlap = overlap;
        bestOffset = lo;
        bestDistance = offWall;
    }
    if (!best) {
        placement.problem = "it lies on no wall";
        return placement;
    }
    placement.narrowed = bestOverlap < openingLength - 2.0 * tolerance;
    door.offset = bestOffset;
    door.width = bestOverlap;
    const auto overlaps = [&](double offset, double width) {
        return door.offset < offset + width - 1e-9 && offset < door.offset + door.width - 1e-9;
    };
    for (const Door& other : best->doors) {
        if (overlaps(other.offset, other.width)) {
            placement.problem = "it overlaps door '" + other.id + "' on wall '" + best->id + "'";
            return placement;
        }
    }
    for (const Window& other : best->windows) {
        if (overlaps(other.offset, other.width)) {
            placement.problem = "it overlaps window '" + other.id + "' on wall '" + best->id + "'";
            return placement;
        }
    }
    placement.wallId = best->id;
    best->doors.push_back(std::move(door));
    return placement;
}

}  // namespace libfloor::geojson
