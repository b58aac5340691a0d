// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Checks shared by the geometry tests: closed and consistently oriented solids, no NaN, and
// the overlap area of two footprints (computed with CGAL Boolean operations in overlap_area.cpp).

#include <libfloor/geometry/building_mesh.hpp>
#include <libfloor/geometry/wall_footprints.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace libfloor::test {

double overlapArea(const std::vector<Vec2>& a, const std::vector<Vec2>& b);

inline bool hasNaN(const MeshPart& part) {
    return std::any_of(part.vertices.begin(), part.vertices.end(), [](const Vec3& v) { return !isFinite(v); });
}

// Every edge is used by exactly two triangles, once in each direction.
inline std::string closednessProblem(const MeshPart& part) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
    for (const auto& t : part.triangles) {
        for (int k = 0; k < 3; ++k) {
            ++directed[{t[static_cast<std::size_t>(k)], t[static_cast<std::size_t>((k + 1) % 3)]}];
        }
    }
    for (const auto& [edge, count] : directed) {
        if (count != 1) {
            return "edge " + std::to_string(edge.first) + "-" + std::to_string(edge.second) + " used " +
                   std::to_string(count) + " times in one direction";
        }
        if (!directed.count({edge.second, edge.first})) {
            return "edge " + std::to_string(edge.first) + "-" + std::to_string(edge.second) + " has no opposite";
        }
    }
    return "";
}

// The same, after splitting every edge at the vertices lying on it (T-junctions of the thesis's
// slice scheme): the surface is geometrically closed.
inline std::string closednessProblemWithTJunctions(const MeshPart& part) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
    for (const auto& t : part.triangles) {
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t a = t[static_cast<std::size_t>(k)];
            const std::uint32_t b = t[static_cast<std::size_t>((k + 1) % 3)];
            const Vec3 pa = part.vertices[a];
            const Vec3 pb = part.vertices[b];
            const Vec3 d = pb - pa;
            const double len2 = dot(d, d);
            std::vector<std::pair<double, std::uint32_t>> on{{0.0, a}, {1.0, b}};
            for (std::uint32_t v = 0; v < part.vertices.size(); ++v) {
                if (v == a || v == b) continue;
                const Vec3 r = part.vertices[v] - pa;
                const double f = dot(r, d) / len2;
                if (f <= 1e-12 || f >= 1.0 - 1e-12) continue;
                const Vec3 off = r - d * f;
                if (dot(off, off) < 1e-18) on.emplace_back(f, v);
            }
            std::sort(on.begin(), on.end());
            for (std::size_t i = 0; i + 1 < on.size(); ++i) {
                ++directed[{on[i].second, on[i + 1].second}];
            }
        }
    }
    for (const auto& [edge, count] : directed) {
        auto opposite = directed.find({edge.second, edge.first});
        if (opposite == directed.end() || opposite->second != count) {
            return "segment " + std::to_string(edge.first) + "-" + std::to_string(edge.second) + " is not matched";
        }
        if (count != 1) {
            return "segment " + std::to_string(edge.first) + "-" + std::to_string(edge.second) + " used " +
                   std::to_string(count) + " times";
        }
    }
    return "";
}

// Positive for outward-facing triangles of a closed surface.
inline double signedVolume(const MeshPart& part) {
    double volume = 0.0;
    for (const auto& t : part.triangles) {
        volume += dot(part.vertices[t[0]], cross(part.vertices[t[1]], part.vertices[t[2]])) / 6.0;
    }
    return volume;
}

inline double polygonArea(const std::vector<Vec2>& ring) {
    double twice = 0.0;
    for (std::size_t i = 0; i < ring.size(); ++i) twice += cross(ring[i], ring[(i + 1) % ring.size()]);
    return 0.5 * twice;
}

inline Wall makeWall(std::string id, Vec2 start, Vec2 end, double thickness = 0.2) {
    Wall wall;
    wall.id = std::move(id);
    wall.start = start;
    wall.end = end;
    wall.thickness = thickness;
    return wall;
}

inline Floor makeFloor(std::vector<Wall> walls) {
    Floor floor;
    floor.id = "f0";
    floor.walls = std::move(walls);
    return floor;
}

// All footprints simple-looking (CCW, area > 0) and pairwise overlap below 1e-6 m².
inline std::string footprintProblem(const FloorFootprints& footprints) {
    for (const WallFootprint& a : footprints.walls) {
        if (a.outline.size() < 3 || polygonArea(a.outline) <= 0.0) return "footprint of " + a.wallId + " is not CCW";
        for (const Vec2& p : a.outline) {
            if (!isFinite(p)) return "footprint of " + a.wallId + " has NaN";
        }
    }
    for (std::size_t i = 0; i < footprints.walls.size(); ++i) {
        for (std::size_t j = i + 1; j < footprints.walls.size(); ++j) {
            const double area = overlapArea(footprints.walls[i].outline, footprints.walls[j].outline);
            if (area > 1e-6) {
                return footprints.walls[i].wallId + " and " + footprints.walls[j].wallId + " overlap by " +
                       std::to_string(area) + " m²";
            }
        }
    }
    return "";
}

}  // namespace libfloor::test
