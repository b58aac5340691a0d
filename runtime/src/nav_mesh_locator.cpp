// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/nav_mesh_locator.hpp>

#include <libfloor_rt/portable_math.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace libfloor::rt {
namespace {

constexpr double kInsideTolerance = 1e-7;  // relative barycentric slack: points on shared edges belong to both

struct Vec {
    double x, y;
};

Vec at(const NavMeshView& mesh, std::uint32_t vertex) { return {mesh.vertices[vertex].x, mesh.vertices[vertex].y}; }

double orient(Vec a, Vec b, double x, double y) { return (b.x - a.x) * (y - a.y) - (b.y - a.y) * (x - a.x); }

// The location of (x, y) on a triangle from its doubled area orient(v0, v1, v2) and the
// orientations of (x, y) against the edges (v1, v2) and (v2, v0): the numerators of the first two
// barycentric weights. Shared by locationOn and moveOnMesh, which has them already.
NavLocation locationFrom(const NavMeshView& mesh, std::uint32_t triangle, double x, double y, double area2, double sideBC,
                         double sideCA) {
    const NavTriangle& t = mesh.triangles[triangle];
    NavLocation location;
    location.triangle = triangle;
    if (area2 == 0.0) {
        location.barycentric[0] = 1.0;
    } else {
        location.barycentric[0] = sideBC / area2;
        location.barycentric[1] = sideCA / area2;
        location.barycentric[2] = 1.0 - location.barycentric[0] - location.barycentric[1];
    }
    double z = 0.0;
    for (int i = 0; i < 3; ++i) z += location.barycentric[i] * mesh.vertices[t.v[i]].z;
    location.position = {x, y, z};
    return location;
}

// A visited mark per triangle that resets in O(1): one generation counter per thread.
struct VisitMarks {
    std::vector<std::uint32_t> marks;
    std::uint32_t generation = 0;
    std::vector<std::uint32_t> queue;

    void begin(std::size_t size) {
        if (marks.size() != size) {
            marks.assign(size, 0);
            generation = 0;
        }
        if (++generation == 0) {
            std::fill(marks.begin(), marks.end(), 0);
            generation = 1;
        }
        queue.clear();
    }
    bool visit(std::uint32_t t) {
        if (marks[t] == generation) return false;
        marks[t] = generation;
        return true;
    }
};

}  // namespace

NavMeshLocator::NavMeshLocator(NavMeshView mesh, double cellSize)
    : m_mesh(mesh), m_cellSize(cellSize > 0.0 && std::isfinite(cellSize) ? cellSize : 2.0) {
    std::uint16_t floors = mesh.floorCount;
    for (const NavTriangle& t : mesh.triangles) floors = std::max<std::uint16_t>(floors, static_cast<std::uint16_t>(t.floor + 1));
    m_grids.resize(floors);
    // Bounds per floor.
    std::vector<double> minX(floors, std::numeric_limits<double>::max()), minY = minX;
    std::vector<double> maxX(floors, std::numeric_limits<double>::lowest()), maxY = maxX;
    for (const NavTriangle& t : mesh.triangles)
        for (std::uint32_t v : t.v) {
            minX[t.floor] = std::min<double>(minX[t.floor], mesh.vertices[v].x);
            minY[t.floor] = std::min<double>(minY[t.floor], mesh.vertices[v].y);
            maxX[t.floor] = std::max<double>(maxX[t.floor], mesh.vertices[v].x);
            maxY[t.floor] = std::max<double>(maxY[t.floor], mesh.vertices[v].y);
        }
    for (std::uint16_t f = 0; f < floors; ++f) {
        FloorGrid& grid = m_grids[f];
        if (minX[f] > maxX[f]) {
            grid.cellStart.assign(1, 0);
            continue;
        }
        grid.minX = minX[f];
        grid.minY = minY[f];
        grid.columns = static_cast<int>(std::floor((maxX[f] - minX[f]) / m_cellSize)) + 1;
        grid.rows = static_cast<int>(std::floor((maxY[f] - minY[f]) / m_cellSize)) + 1;
        grid.cellStart.assign(static_cast<std::size_t>(grid.columns) * static_cast<std::size_t>(grid.rows) + 1, 0);
    }
    // Two passes (count, fill) over each triangle's bounding box of cells.
    auto forCells = [&](const NavTriangle& t, auto&& visit) {
        const FloorGrid& grid = m_grids[t.floor];
        double x0 = std::numeric_limits<double>::max(), y0 = x0, x1 = std::numeric_limits<double>::lowest(), y1 = x1;
        for (std::uint32_t v : t.v) {
            x0 = std::min<double>(x0, mesh.vertices[v].x);
            y0 = std::min<double>(y0, mesh.vertices[v].y);
            x1 = std::max<double>(x1, mesh.vertices[v].x);
            y1 = std::max<double>(y1, mesh.vertices[v].y);
        }
        const int c0 = std::clamp(static_cast<int>((x0 - grid.minX) / m_cellSize), 0, grid.columns - 1);
        const int c1 = std::clamp(static_cast<int>((x1 - grid.minX) / m_cellSize), 0, grid.columns - 1);
        const int r0 = std::clamp(static_cast<int>((y0 - grid.minY) / m_cellSize), 0, grid.rows - 1);
        const int r1 = std::clamp(static_cast<int>((y1 - grid.minY) / m_cellSize), 0, grid.rows - 1);
        for (int r = r0; r <= r1; ++r)
            for (int c = c0; c <= c1; ++c) visit(static_cast<std::size_t>(r) * static_cast<std::size_t>(grid.columns) + static_cast<std::size_t>(c));
    };
    for (const NavTriangle& t : mesh.triangles) forCells(t, [&](std::size_t cell) { ++m_grids[t.floor].cellStart[cell + 1]; });
    for (FloorGrid& grid : m_grids) {
        for (std::size_t i = 1; i < grid.cellStart.size(); ++i) grid.cellStart[i] += grid.cellStart[i - 1];
        grid.items.resize(grid.cellStart.back());
    }
    std::vector<std::vector<std::uint32_t>> fill(floors);
    for (std::uint16_t f = 0; f < floors; ++f) fill[f].assign(m_grids[f].cellStart.begin(), m_grids[f].cellStart.end() - 1);
    for (std::uint32_t i = 0; i < mesh.triangles.size(); ++i) {
        const NavTriangle& t = mesh.triangles[i];
        forCells(t, [&](std::size_t cell) { m_grids[t.floor].items[fill[t.floor][cell]++] = i; });
    }
}

bool NavMeshLocator::contains(std::uint32_t triangle, double x, double y) const {
    const NavTriangle& t = m_mesh.triangles[triangle];
    const Vec a = at(m_mesh, t.v[0]), b = at(m_mesh, t.v[1]), c = at(m_mesh, t.v[2]);
    const double area2 = orient(a, b, c.x, c.y);
    const double slack = -kInsideTolerance * std::abs(area2);
    return orient(a, b, x, y) >= slack && orient(b, c, x, y) >= slack && orient(c, a, x, y) >= slack;
}

NavLocation NavMeshLocator::locationOn(std::uint32_t triangle, double x, double y) const {
    const NavTriangle& t = m_mesh.triangles[triangle];
    const Vec a = at(m_mesh, t.v[0]), b = at(m_mesh, t.v[1]), c = at(m_mesh, t.v[2]);
    return locationFrom(m_mesh, triangle, x, y, orient(a, b, c.x, c.y), orient(b, c, x, y), orient(c, a, x, y));
}

double NavMeshLocator::triangleDistance(std::uint32_t triangle, double x, double y) const {
    if (contains(triangle, x, y)) return 0.0;
    const NavTriangle& t = m_mesh.triangles[triangle];
    double best = std::numeric_limits<double>::max();
    for (int i = 0; i < 3; ++i) {
        const Vec a = at(m_mesh, t.v[i]), b = at(m_mesh, t.v[(i + 1) % 3]);
        const double dx = b.x - a.x, dy = b.y - a.y;
        const double len2 = dx * dx + dy * dy;
        const double s = len2 > 0.0 ? std::clamp(((x - a.x) * dx + (y - a.y) * dy) / len2, 0.0, 1.0) : 0.0;
        best = std::min(best, portable::hypot(x - (a.x + s * dx), y - (a.y + s * dy)));
    }
    return best;
}

std::optional<NavLocation> NavMeshLocator::locate(NavPosition position, double maxHeightDifference) const {
    std::optional<NavLocation> best;
    double bestDz = maxHeightDifference;
    for (const FloorGrid& grid : m_grids) {
        if (grid.columns == 0) continue;
        const double cx = (position.x - grid.minX) / m_cellSize;
        const double cy = (position.y - grid.minY) / m_cellSize;
        if (!(cx >= 0.0 && cy >= 0.0 && cx < grid.columns && cy < grid.rows)) continue;
        const std::size_t cell = static_cast<std::size_t>(cy) * static_cast<std::size_t>(grid.columns) + static_cast<std::size_t>(cx);
        for (std::uint32_t i = grid.cellStart[cell]; i < grid.cellStart[cell + 1]; ++i) {
            const std::uint32_t t = grid.items[i];
            if (!contains(t, position.x, position.y)) continue;
            NavLocation location = locationOn(t, position.x, position.y);
            const double dz = std::abs(location.position.z - position.z);
            if (dz <= bestDz) {
                bestDz = dz;
                best = location;
            }
        }
    }
    return best;
}

std::optional<NavLocation> NavMeshLocator::locateNear(NavPosition position, std::uint32_t startTriangle, double searchRadius,
                                                      double maxHeightDifference) const {
    if (startTriangle >= m_mesh.triangles.size()) return std::nullopt;
    thread_local VisitMarks marks;
    marks.begin(m_mesh.triangles.size());
    marks.visit(startTriangle);
    marks.queue.push_back(startTriangle);
    std::optional<NavLocation> best;
    double bestDz = maxHeightDifference;
    for (std::size_t head = 0; head < marks.queue.size(); ++head) {
        const std::uint32_t t = marks.queue[head];
        if (contains(t, position.x, position.y)) {
            NavLocation location = locationOn(t, position.x, position.y);
            const double dz = std::abs(location.position.z - position.z);
            if (dz <= bestDz) {
                bestDz = dz;
                best = location;
                if (dz < 1e-3) break;
            }
        }
        for (std::int32_t n : m_mesh.triangles[t].neighbour) {
            if (n < 0) continue;
            const auto next = static_cast<std::uint32_t>(n);
            if (!marks.visit(next)) continue;
            if (triangleDistance(next, position.x, position.y) <= searchRadius) marks.queue.push_back(next);
        }
    }
    return best;
}

MoveResult NavMeshLocator::moveOnMesh(NavPosition start, std::uint32_t startTriangle, double targetX, double targetY) const {
    MoveResult result;
    if (startTriangle >= m_mesh.triangles.size()) return result;
    const auto blocked = [&] {
        result.outcome = MoveOutcome::Blocked;
        result.location = locationOn(startTriangle, start.x, start.y);
        return result;
    };
    std::uint32_t current = startTriangle;
    std::int32_t cameFrom = -1;
    // A straight line crosses each triangle at most once; the bound only guards against
    // cycling on degenerate input.
    for (std::size_t step = 0; step <= m_mesh.triangles.size(); ++step) {
        // The target against each edge (v[i], v[(i+1)%3]): once for the inside test (contains),
        // the location on the triangle (locationOn) and the choice of the exit edge.
        const NavTriangle& t = m_mesh.triangles[current];
        const Vec corner[3] = {at(m_mesh, t.v[0]), at(m_mesh, t.v[1]), at(m_mesh, t.v[2])};
        double side[3];
        for (int i = 0; i < 3; ++i) side[i] = orient(corner[i], corner[(i + 1) % 3], targetX, targetY);
        const double area2 = orient(corner[0], corner[1], corner[2].x, corner[2].y);
        const double slack = -kInsideTolerance * std::abs(area2);
        if (side[0] >= slack && side[1] >= slack && side[2] >= slack) {
            result.outcome = MoveOutcome::Reached;
            result.location = locationFrom(m_mesh, current, targetX, targetY, area2, side[1], side[2]);
            return result;
        }
        // Leave through the edge whose line the segment crosses first, among those with the
        // target on their outer side (never back through the edge we came in by).
        int exitEdge = -1;
        double exitParameter = std::numeric_limits<double>::max();
        for (int i = 0; i < 3; ++i) {
            if (t.neighbour[i] == cameFrom && cameFrom >= 0) continue;
            if (side[i] >= 0.0) continue;
            const double startSide = orient(corner[i], corner[(i + 1) % 3], start.x, start.y);
            const double denominator = startSide - side[i];
            const double parameter = denominator > 0.0 ? startSide / denominator : 0.0;
            if (parameter < exitParameter) {
                exitParameter = parameter;
                exitEdge = i;
            }
        }
        if (exitEdge < 0 || t.neighbour[exitEdge] < 0) return blocked();
        cameFrom = static_cast<std::int32_t>(current);
        current = static_cast<std::uint32_t>(t.neighbour[exitEdge]);
    }
    return blocked();
}

}  // namespace libfloor::rt
