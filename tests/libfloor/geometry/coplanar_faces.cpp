// SPDX-License-Identifier: GPL-3.0-or-later
#include "coplanar_faces.hpp"

#include "geometry_checks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <tuple>

namespace libfloor::test {
namespace {

struct PlacedTriangle {
    std::size_t part = 0;
    Vec3 normal;
    double offset = 0.0;
    std::array<Vec3, 3> corners;
};

std::string partName(const MeshPart& part) {
    return std::string(toString(part.meshClass)) + " " + part.elementId + " (floor " + part.floorId + ")";
}

// The triangle seen along the normal's largest component, as a 2D ring.
std::vector<Vec2> projected(const PlacedTriangle& triangle) {
    const double ax = std::abs(triangle.normal.x), ay = std::abs(triangle.normal.y), az = std::abs(triangle.normal.z);
    std::vector<Vec2> ring;
    for (const Vec3& p : triangle.corners) {
        if (az >= ax && az >= ay) {
            ring.push_back({p.x, p.y});
        } else if (ay >= ax) {
            ring.push_back({p.x, p.z});
        } else {
            ring.push_back({p.y, p.z});
        }
    }
    return ring;
}

bool boxesOverlap(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
    auto range = [](const std::vector<Vec2>& ring, double Vec2::*axis) {
        auto [lo, hi] = std::minmax_element(ring.begin(), ring.end(),
                                            [axis](const Vec2& p, const Vec2& q) { return p.*axis < q.*axis; });
        return std::pair{(*lo).*axis, (*hi).*axis};
    };
    for (double Vec2::*axis : {&Vec2::x, &Vec2::y}) {
        const auto [aLo, aHi] = range(a, axis);
        const auto [bLo, bHi] = range(b, axis);
        if (aHi <= bLo || bHi <= aLo) {
            return false;
        }
    }
    return true;
}

}  // namespace

std::vector<CoplanarOverlap> findCoplanarOverlaps(const BuildingMesh& mesh, bool horizontalOnly, double planeTolerance,
                                                  double minArea) {
    std::vector<PlacedTriangle> triangles;
    for (std::size_t p = 0; p < mesh.parts.size(); ++p) {
        const MeshPart& part = mesh.parts[p];
        for (const auto& t : part.triangles) {
            PlacedTriangle triangle{p, {}, 0.0, {part.vertices[t[0]], part.vertices[t[1]], part.vertices[t[2]]}};
            const Vec3 n = cross(triangle.corners[1] - triangle.corners[0], triangle.corners[2] - triangle.corners[0]);
            const double length = std::sqrt(dot(n, n));
            if (!(length > 1e-12)) {
                continue;  // zero-area triangles cover nothing
            }
            triangle.normal = n * (1.0 / length);
            if (horizontalOnly && std::abs(std::abs(triangle.normal.z) - 1.0) > planeTolerance) {
                continue;
            }
            triangle.offset = dot(triangle.normal, triangle.corners[0]);
            triangles.push_back(triangle);
        }
    }
    // Sweep in plane offset so that only triangles of nearly the same offset are compared.
    std::sort(triangles.begin(), triangles.end(),
              [](const PlacedTriangle& a, const PlacedTriangle& b) { return a.offset < b.offset; });
    std::map<std::tuple<std::size_t, std::size_t, long long>, CoplanarOverlap> found;
    for (std::size_t i = 0; i < triangles.size(); ++i) {
        for (std::size_t j = i + 1; j < triangles.size() && triangles[j].offset - triangles[i].offset <= planeTolerance; ++j) {
            const PlacedTriangle& a = triangles[i];
            const PlacedTriangle& b = triangles[j];
            if (a.part == b.part) {
                continue;
            }
            const Vec3 dn = a.normal - b.normal;
            if (std::abs(dn.x) > planeTolerance || std::abs(dn.y) > planeTolerance || std::abs(dn.z) > planeTolerance) {
                continue;
            }
            const std::vector<Vec2> ringA = projected(a);
            const std::vector<Vec2> ringB = projected(b);
            if (!boxesOverlap(ringA, ringB)) {
                continue;  // cheap rejection before the exact intersection
            }
            const double area = std::abs(overlapArea(ringA, ringB)) /
                                std::max({std::abs(a.normal.x), std::abs(a.normal.y), std::abs(a.normal.z)});
            if (area < minArea) {
                continue;
            }
            const std::size_t first = std::min(a.part, b.part);
            const std::size_t second = std::max(a.part, b.part);
            const auto key = std::make_tuple(first, second, std::llround(a.offset / planeTolerance));
            CoplanarOverlap& entry = found[key];
            if (area > entry.area) {
                entry = {partName(mesh.parts[first]), partName(mesh.parts[second]), a.normal, a.offset, area};
            }
        }
    }
    std::vector<CoplanarOverlap> result;
    for (const auto& [key, overlap] : found) {
        result.push_back(overlap);
    }
    return result;
}

std::string describe(const CoplanarOverlap& overlap) {
    char buffer[160];
    std::snprintf(buffer, sizeof buffer, " in the plane n=(%.3f, %.3f, %.3f), offset %.6f m, overlap %.4g m²",
                  overlap.normal.x, overlap.normal.y, overlap.normal.z, overlap.offset, overlap.area);
    return overlap.first + " and " + overlap.second + buffer;
}

}  // namespace libfloor::test
