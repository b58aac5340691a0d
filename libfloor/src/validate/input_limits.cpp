// SPDX-License-Identifier: GPL-3.0-or-later
#include <libfloor/validate/input_limits.hpp>

#include "diagnostic_sink.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

namespace libfloor {
namespace {

// A wall footprint as an oriented rectangle: centre, unit direction, half length, half width.
struct Footprint {
    Vec2 a;
    Vec2 b;
    Vec2 centre;
    Vec2 direction;
    double halfLength = 0.0;
    double halfWidth = 0.0;
    double xmin = 0.0, ymin = 0.0, xmax = 0.0, ymax = 0.0;
};

constexpr double kJoinTolerance = 1e-3;  // metres: ends this close are one joint
constexpr double kOverlapTolerance = 1e-9;
constexpr std::size_t kOverlapCountFactor = 100;

std::optional<Footprint> footprintOf(const Wall& wall) {
    if (!isFinite(wall.start) || !isFinite(wall.end) || !std::isfinite(wall.thickness)) return std::nullopt;
    Footprint f;
    f.a = wall.start;
    f.b = wall.end;
    const double length = distance(wall.start, wall.end);
    f.centre = {(wall.start.x + wall.end.x) / 2, (wall.start.y + wall.end.y) / 2};
    f.direction = length > 0 ? Vec2{(wall.end.x - wall.start.x) / length, (wall.end.y - wall.start.y) / length} : Vec2{1, 0};
    f.halfLength = length / 2;
    f.halfWidth = std::max(0.0, wall.thickness / 2);
    const double ex = std::fabs(f.direction.x) * f.halfLength + std::fabs(f.direction.y) * f.halfWidth;
    const double ey = std::fabs(f.direction.y) * f.halfLength + std::fabs(f.direction.x) * f.halfWidth;
    f.xmin = f.centre.x - ex;
    f.xmax = f.centre.x + ex;
    f.ymin = f.centre.y - ey;
    f.ymax = f.centre.y + ey;
    // Beyond the validator's extent the grid below would have no usable cell size; such walls are its errors.
    constexpr double kFar = 1e9;
    if (!(std::fabs(f.xmin) < kFar && std::fabs(f.xmax) < kFar && std::fabs(f.ymin) < kFar && std::fabs(f.ymax) < kFar))
        return std::nullopt;
    return f;
}

bool near(Vec2 p, Vec2 q) { return std::fabs(p.x - q.x) <= kJoinTolerance && std::fabs(p.y - q.y) <= kJoinTolerance; }

bool joined(const Footprint& f, const Footprint& g) { return near(f.a, g.a) || near(f.a, g.b) || near(f.b, g.a) || near(f.b, g.b); }

// Separating axes of two oriented rectangles: their four edge directions.
bool overlap(const Footprint& f, const Footprint& g) {
    const Vec2 d{g.centre.x - f.centre.x, g.centre.y - f.centre.y};
    const std::array<Vec2, 4> axes{f.direction, Vec2{-f.direction.y, f.direction.x}, g.direction, Vec2{-g.direction.y, g.direction.x}};
    for (const Vec2& axis : axes) {
        const auto extent = [&](const Footprint& r) {
            return std::fabs(r.direction.x * axis.x + r.direction.y * axis.y) * r.halfLength +
                   std::fabs(-r.direction.y * axis.x + r.direction.x * axis.y) * r.halfWidth;
        };
        if (std::fabs(d.x * axis.x + d.y * axis.y) >= extent(f) + extent(g) - kOverlapTolerance) return false;
    }
    return true;
}

// Overlapping pairs by a uniform grid over the footprints' bounding boxes, each pair tested in
// the one cell that holds the lower-left corner of their boxes' intersection.
std::size_t countOverlaps(const std::vector<Footprint>& walls, std::size_t cap) {
    if (walls.size() < 2) return 0;
    double xmin = walls[0].xmin, ymin = walls[0].ymin, xmax = walls[0].xmax, ymax = walls[0].ymax;
    double extentSum = 0.0;
    for (const Footprint& f : walls) {
        xmin = std::min(xmin, f.xmin);
        ymin = std::min(ymin, f.ymin);
        xmax = std::max(xmax, f.xmax);
        ymax = std::max(ymax, f.ymax);
        extentSum += std::max(f.xmax - f.xmin, f.ymax - f.ymin);
    }
    // Cells about as large as a typical footprint, and no more cells than four per wall.
    const double width = std::max(xmax - xmin, 1e-3), height = std::max(ymax - ymin, 1e-3);
    double cell = std::max(extentSum / static_cast<double>(walls.size()), 1e-3);
    const double minCell = std::sqrt(width * height / (4.0 * static_cast<double>(walls.size())));
    cell = std::max(cell, minCell);
    const auto columns = static_cast<std::size_t>(std::min(width / cell, 1e6)) + 1;
    const auto rows = static_cast<std::size_t>(std::min(height / cell, 1e6)) + 1;
    const auto column = [&](double x) { return std::min(columns - 1, static_cast<std::size_t>(std::max(0.0, (x - xmin) / cell))); };
    const auto row = [&](double y) { return std::min(rows - 1, static_cast<std::size_t>(std::max(0.0, (y - ymin) / cell))); };

    std::vector<std::vector<std::uint32_t>> cells(columns * rows);
    for (std::uint32_t i = 0; i < walls.size(); ++i)
        for (std::size_t r = row(walls[i].ymin); r <= row(walls[i].ymax); ++r)
            for (std::size_t c = column(walls[i].xmin); c <= column(walls[i].xmax); ++c) cells[r * columns + c].push_back(i);

    std::size_t count = 0;
    for (std::size_t r = 0; r < rows; ++r) {
        for (std::size_t c = 0; c < columns; ++c) {
            const std::vector<std::uint32_t>& here = cells[r * columns + c];
            for (std::size_t p = 0; p < here.size(); ++p) {
                const Footprint& f = walls[here[p]];
                for (std::size_t q = p + 1; q < here.size(); ++q) {
                    const Footprint& g = walls[here[q]];
                    if (f.xmax <= g.xmin || g.xmax <= f.xmin || f.ymax <= g.ymin || g.ymax <= f.ymin) continue;
                    if (column(std::max(f.xmin, g.xmin)) != c || row(std::max(f.ymin, g.ymin)) != r) continue;
                    if (joined(f, g) || !overlap(f, g)) continue;
                    if (++count > cap) return count;
                }
            }
        }
    }
    return count;
}

std::string floorPointer(std::size_t f) { return "/floors/" + std::to_string(f); }

std::string quoted(const std::string& id) { return "'" + id + "'"; }

void checkPolygonPoints(std::vector<Diagnostic>& diagnostics, const std::vector<Vec2>& points, const std::string& id,
                        const std::string& owner, const std::string& pointer, const InputLimits& limits) {
    if (points.size() <= limits.maxPolygonPoints) return;
    diagnostics.push_back(makeDiagnostic(
        Severity::Error, "polygon-too-many-points", id, pointer,
        owner + " has " + std::to_string(points.size()) + " points, more than the limit of " +
            std::to_string(limits.maxPolygonPoints) + " points per polygon (docs/limits.md).",
        "Simplify the outline (an importer's curve tolerance, or the editor's simplify), or split it into several polygons."));
}

FloorSize countSegments(const Floor& floor) {
    FloorSize size;
    size.walls = floor.walls.size();
    for (const Wall& wall : floor.walls) size.doors += wall.doors.size();
    for (const FloorPolygon& polygon : floor.polygons) size.polygonEdges += polygon.points.size();
    // Walkable rooms are only labels to the walkable surface; the others are obstacles in it.
    for (const Room& room : floor.rooms)
        if (!room.walkable) size.roomEdges += room.points.size();
    return size;
}

}  // namespace

FloorSize measureFloor(const Floor& floor, std::size_t overlapCountCap) {
    FloorSize size = countSegments(floor);
    std::vector<Footprint> footprints;
    footprints.reserve(floor.walls.size());
    for (const Wall& wall : floor.walls)
        if (std::optional<Footprint> f = footprintOf(wall)) footprints.push_back(*f);
    size.wallOverlaps = countOverlaps(footprints, overlapCountCap);
    return size;
}

namespace {

// The summed area of the add polygons; polygons with a point that is not finite are the validator's.
double addArea(const Floor& floor) {
    double total = 0.0;
    for (const FloorPolygon& polygon : floor.polygons) {
        if (polygon.role != PolygonRole::Add) continue;
        double twice = 0.0;
        bool finite = true;
        for (std::size_t i = 0; i < polygon.points.size(); ++i) {
            const Vec2 a = polygon.points[i], b = polygon.points[(i + 1) % polygon.points.size()];
            finite = finite && isFinite(a);
            twice += a.x * b.y - b.x * a.y;
        }
        if (finite && std::isfinite(twice)) total += std::fabs(twice) / 2.0;
    }
    return total;
}

std::string wholeNumber(double value) { return std::to_string(static_cast<long long>(std::llround(std::min(value, 9e18)))); }

}  // namespace

std::vector<Diagnostic> checkInputLimits(const Building& building, const InputLimits& limits, double maxEdgeLength) {
    std::vector<Diagnostic> diagnostics;
    for (std::size_t f = 0; f < building.floors.size(); ++f) {
        const Floor& floor = building.floors[f];
        const std::string pointer = floorPointer(f);
        const std::string owner = "floor " + quoted(floor.id);
        for (std::size_t p = 0; p < floor.polygons.size(); ++p)
            checkPolygonPoints(diagnostics, floor.polygons[p].points, floor.polygons[p].id, "floor polygon " + quoted(floor.polygons[p].id),
                               pointer + "/polygons/" + std::to_string(p) + "/points", limits);
        for (std::size_t r = 0; r < floor.rooms.size(); ++r)
            checkPolygonPoints(diagnostics, floor.rooms[r].points, floor.rooms[r].id, "room " + quoted(floor.rooms[r].id),
                               pointer + "/rooms/" + std::to_string(r) + "/points", limits);

        // Both counts, so that a floor of crossing walls hears about its overlaps too; the overlap count
        // stops at its cap however many walls there are.
        const FloorSize size = countSegments(floor);
        if (size.segments() > limits.maxSegmentsPerFloor) {
            diagnostics.push_back(makeDiagnostic(
                Severity::Error, "floor-too-many-segments", floor.id, pointer,
                owner + " has " + std::to_string(size.segments()) + " segments (" + std::to_string(size.walls) + " walls, " +
                    std::to_string(size.polygonEdges) + " floor polygon edges, " + std::to_string(size.roomEdges) +
                    " non-walkable room edges), more than the limit of " + std::to_string(limits.maxSegmentsPerFloor) +
                    " per floor (docs/limits.md).",
                "Merge collinear wall pieces into one wall (a CAD import often splits each wall into many short lines), "
                "leave out hatching and furniture layers, or split the floor into several floors."));
        }
        const double area = addArea(floor);
        const double allowed = limits.maxFloorArea * (maxEdgeLength / 2.0) * (maxEdgeLength / 2.0);
        if (area > allowed) {
            diagnostics.push_back(makeDiagnostic(
                Severity::Error, "floor-too-large", floor.id, pointer + "/polygons",
                owner + " covers " + wholeNumber(area) + " m² (its add polygons), more than the limit of " + wholeNumber(allowed) +
                    " m² at a longest mesh edge of " + validation::formatMetres(maxEdgeLength) + " (docs/limits.md).",
                "Check the unit (millimetres read as metres make a floor a million times larger), split the floor, or "
                "build with a longer --max-edge: the limit grows with its square."));
        }
        if (size.doors > limits.maxDoorsPerFloor) {
            diagnostics.push_back(makeDiagnostic(
                Severity::Error, "floor-too-many-doors", floor.id, pointer,
                owner + " has " + std::to_string(size.doors) + " doors, more than the limit of " +
                    std::to_string(limits.maxDoorsPerFloor) + " per floor (docs/limits.md).",
                "Split the floor into several floors (one per wing or building part), or leave out doors that are "
                "never closed (an opening in a wall can be a gap between two walls instead)."));
        }
        // Counted on to a multiple of the limit, so that the message can say how far beyond it the floor is.
        const std::size_t cap = kOverlapCountFactor * limits.maxWallOverlapsPerFloor;
        const std::size_t overlaps = measureFloor(floor, cap).wallOverlaps;
        if (overlaps > limits.maxWallOverlapsPerFloor) {
            const std::string counted = overlaps > cap ? "more than " + std::to_string(cap) : std::to_string(overlaps);
            diagnostics.push_back(makeDiagnostic(
                Severity::Error, "floor-too-many-wall-overlaps", floor.id, pointer,
                owner + ": " + counted + " pairs of its " + std::to_string(size.walls) +
                    " walls overlap (other than walls joined at an end), more than the limit of " +
                    std::to_string(limits.maxWallOverlapsPerFloor) + " per floor (docs/limits.md).",
                "Walls should meet at their ends, not cross or lie on top of each other: remove duplicated walls "
                "and hatching, and split walls where others meet them."));
        }
    }
    for (std::size_t e = 0; e < building.elevators.size(); ++e)
        checkPolygonPoints(diagnostics, building.elevators[e].shaft, building.elevators[e].id,
                           "the shaft of elevator " + quoted(building.elevators[e].id), "/elevators/" + std::to_string(e) + "/shaft",
                           limits);
    return diagnostics;
}

std::optional<Diagnostic> checkPredictionLimit(const Building& building, std::size_t accessPoints, std::size_t meshVertices,
                                               std::size_t gridVertices, bool gridIncluded, const InputLimits& limits) {
    const std::size_t points = meshVertices + (gridIncluded ? gridVertices : 0);
    // Compared by division: the product of two large counts may not fit.
    if (accessPoints == 0 || points <= limits.maxPredictionValues / accessPoints) return std::nullopt;
    std::string where = std::to_string(meshVertices) + " mesh vertices";
    if (gridIncluded) where += " + " + std::to_string(gridVertices) + " grid vertices";
    std::string hint = gridIncluded ? "Build with --no-grid (the grid's points are most of them), or " : "Build with ";
    hint += "a longer --max-edge for fewer mesh vertices, or with fewer access points (mapcompiler fit-wifi "
            "--add-access-points N with a larger N adds only the APs seen more often); --prediction-budget "
            "then caps what is stored of the rest.";
    const std::string values = points <= SIZE_MAX / accessPoints ? std::to_string(accessPoints * points)
                                                                 : "more than " + std::to_string(SIZE_MAX);
    return makeDiagnostic(Severity::Error, "build-too-many-predictions", building.id, "/accessPoints",
                          "Wi-Fi prediction would compute " + std::to_string(accessPoints) + " access points x " + where +
                              " = " + values + " values, more than the limit of " + std::to_string(limits.maxPredictionValues) +
                              " (docs/limits.md).",
                          std::move(hint));
}

std::optional<Diagnostic> checkBundleLimit(const Building& building, std::size_t bundleBytes, bool gridIncluded,
                                           const InputLimits& limits) {
    if (bundleBytes <= limits.maxBundleBytes) return std::nullopt;
    return makeDiagnostic(Severity::Error, "bundle-too-large", building.id, "",
                          "the bundle would take " + std::to_string(bundleBytes) + " bytes, more than the limit of " +
                              std::to_string(limits.maxBundleBytes) + " bytes (docs/limits.md).",
                          std::string(gridIncluded ? "Build with --no-grid, or " : "Build with ") +
                              "a --prediction-budget in MiB (most of a large bundle is Wi-Fi predictions), or raise "
                              "--prediction-threshold to store fewer of them.");
}

}  // namespace libfloor
