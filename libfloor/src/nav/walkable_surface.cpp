// SPDX-License-Identifier: GPL-3.0-or-later
// Step 1 of the spatial models: the walkable surface, with exact polygon Booleans (CGAL).
#include <libfloor/nav/walkable_surface.hpp>

#include <libfloor/geometry/building_geometry.hpp>

#include "nav/walkable_surface_stairs.hpp"

#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_set_2.h>
#include <CGAL/Polygon_with_holes_2.h>
#include <CGAL/convex_hull_2.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

namespace libfloor {
namespace {

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using Point = Kernel::Point_2;
using Polygon = CGAL::Polygon_2<Kernel>;
using PolygonWH = CGAL::Polygon_with_holes_2<Kernel>;
using PolygonSet = CGAL::Polygon_set_2<Kernel>;

constexpr double kMinRegionArea = 1e-4;    // m²: smaller leftovers of the Booleans are dropped
constexpr double kDoorOverlap = 0.01;      // m: door openings reach this far into the eroded floor
constexpr double kJointProbeDepth = 0.02;  // m: how far beyond a stair end we look for floor
constexpr double kStairHeightTolerance = 0.02;
constexpr int kOctagonSides = 8;
// Input corners are snapped to a micrometre grid: values meant to be equal but computed apart
// (a stairwell edge at 59.300000000000004, the stair's end at 59.3) must be equal in the exact
// Booleans, or a hair-thin sliver stays open and the erosion widens it to the clearance.
constexpr double kSnapGrid = 1e-6;

double toDouble(const Kernel::FT& value) { return CGAL::to_double(value.exact()); }
double snapped(double value) {
    if (!(std::abs(value) < 1e7)) return value;  // 10 000 km away: snapping would overflow
    return std::round(value / kSnapGrid) / (1.0 / kSnapGrid);
}
Point snappedPoint(double x, double y) { return Point(snapped(x), snapped(y)); }
Vec2 toVec(const Point& p) { return {toDouble(p.x()), toDouble(p.y())}; }

// A simple, counter-clockwise exact polygon, or nothing for degenerate or self-intersecting input.
std::optional<Polygon> makePolygon(const std::vector<Vec2>& points) {
    std::vector<Point> exact;
    for (const Vec2& p : points) {
        if (!isFinite(p)) return std::nullopt;
        const Point q = snappedPoint(p.x, p.y);
        if (exact.empty() || exact.back() != q) exact.push_back(q);
    }
    while (exact.size() > 1 && exact.front() == exact.back()) exact.pop_back();
    if (exact.size() < 3) return std::nullopt;
    Polygon polygon(exact.begin(), exact.end());
    if (!polygon.is_simple()) return std::nullopt;
    const CGAL::Orientation orientation = polygon.orientation();
    if (orientation == CGAL::COLLINEAR) return std::nullopt;
    if (orientation == CGAL::CLOCKWISE) polygon.reverse_orientation();
    return polygon;
}

double area(const PolygonWH& polygon) {
    double a = toDouble(polygon.outer_boundary().area());
    for (auto h = polygon.holes_begin(); h != polygon.holes_end(); ++h) a -= std::abs(toDouble(h->area()));
    return a;
}

std::vector<PolygonWH> pieces(const PolygonSet& set) {
    std::vector<PolygonWH> result;
    set.polygons_with_holes(std::back_inserter(result));
    std::erase_if(result, [](const PolygonWH& p) { return area(p) < kMinRegionArea; });
    return result;
}

double area(const PolygonSet& set) {
    double total = 0.0;
    for (const PolygonWH& p : pieces(set)) total += area(p);
    return total;
}

PolygonSet joined(const std::vector<Polygon>& polygons) {
    PolygonSet set;
    if (!polygons.empty()) set.join(polygons.begin(), polygons.end());
    return set;
}

// The edge (a, b) grown by a circumscribed octagon of inradius r: a convex "capsule".
Polygon capsule(Vec2 a, Vec2 b, double r) {
    using InexactPoint = CGAL::Exact_predicates_inexact_constructions_kernel::Point_2;
    const double circumradius = r / std::cos(std::numbers::pi / kOctagonSides);
    std::vector<InexactPoint> points;
    for (int k = 0; k < kOctagonSides; ++k) {
        const double angle = std::numbers::pi / kOctagonSides * (2 * k + 1);
        const double dx = circumradius * std::cos(angle);
        const double dy = circumradius * std::sin(angle);
        points.emplace_back(a.x + dx, a.y + dy);
        points.emplace_back(b.x + dx, b.y + dy);
    }
    std::vector<InexactPoint> hull;
    CGAL::convex_hull_2(points.begin(), points.end(), std::back_inserter(hull));
    Polygon polygon;
    for (const InexactPoint& p : hull) polygon.push_back(Point(p.x(), p.y()));
    return polygon;
}

// Minkowski erosion of `area` by the octagon: remove a capsule around every boundary edge.
PolygonSet erode(const PolygonSet& area, double r) {
    if (r <= 0.0) return area;
    std::vector<Polygon> capsules;
    auto addRing = [&](const Polygon& ring) {
        for (auto e = ring.edges_begin(); e != ring.edges_end(); ++e)
            capsules.push_back(capsule(toVec(e->source()), toVec(e->target()), r));
    };
    std::vector<PolygonWH> parts;
    area.polygons_with_holes(std::back_inserter(parts));
    for (const PolygonWH& p : parts) {
        addRing(p.outer_boundary());
        for (auto h = p.holes_begin(); h != p.holes_end(); ++h) addRing(*h);
    }
    PolygonSet result = area;
    if (!capsules.empty()) result.difference(joined(capsules));
    return result;
}

Polygon rectangle(Vec2 origin, Vec2 along, Vec2 across, double from, double to, double halfWidth) {
    const Vec2 a = origin + along * from - across * halfWidth;
    const Vec2 b = origin + along * to - across * halfWidth;
    const Vec2 c = origin + along * to + across * halfWidth;
    const Vec2 d = origin + along * from + across * halfWidth;
    Polygon polygon;
    for (Vec2 p : {a, b, c, d}) polygon.push_back(Point(p.x, p.y));
    if (polygon.orientation() == CGAL::CLOCKWISE) polygon.reverse_orientation();
    return polygon;
}

struct ExactRegion {
    SurfaceRegion region;  // everything but the area
    PolygonWH shape;
};

struct StairWork {
    const Stair* stair = nullptr;
    std::size_t index = 0;
    std::size_t lowerFloor = 0;
    std::size_t upperFloor = 0;
    std::vector<detail::StairQuadShape> quads;
};

struct FloorWork {
    std::vector<ExactRegion> regions;
    PolygonSet flatWalkable;  // floor, outdoor, doors and elevators: what a stair end must touch
};

bool servesFloor(const Elevator& elevator, const Floor& floor) {
    return std::find(elevator.floors.begin(), elevator.floors.end(), floor.id) != elevator.floors.end();
}

// Shafts are obstacles on every floor they pass, stops or not.
bool shaftPasses(const Building& building, const Elevator& elevator, const Floor& floor) {
    if (servesFloor(elevator, floor)) return true;
    double low = INFINITY, high = -INFINITY;
    for (const std::string& id : elevator.floors)
        if (const Floor* f = findFloor(building, id)) {
            low = std::min(low, f->elevation);
            high = std::max(high, f->elevation);
        }
    return floor.elevation > low && floor.elevation < high;
}

Polygon quadPolygon(const detail::StairQuadShape& quad) {
    Polygon polygon;
    for (const Vec3& c : quad.corners) polygon.push_back(snappedPoint(c.x, c.y));
    return polygon;
}

std::optional<Polygon> bandPolygon(const detail::StairQuadShape& quad, double zLow, double zHigh) {
    const std::vector<Vec2> ring = detail::stairQuadBand(quad, zLow, zHigh);
    if (ring.empty()) return std::nullopt;
    return makePolygon(ring);
}

// The vertices of a set of rings, sorted by x, for finding the ones inside an edge.
struct VertexPool {
    std::vector<Point> points;
    std::vector<double> xs;
};

VertexPool makePool(const std::vector<const ExactRegion*>& regions) {
    std::vector<std::pair<double, Point>> all;
    auto addRing = [&](const Polygon& ring) {
        for (const Point& p : ring.vertices()) all.emplace_back(toDouble(p.x()), p);
    };
    for (const ExactRegion* r : regions) {
        addRing(r->shape.outer_boundary());
        for (auto h = r->shape.holes_begin(); h != r->shape.holes_end(); ++h) addRing(*h);
    }
    std::stable_sort(all.begin(), all.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    VertexPool pool;
    for (auto& [x, p] : all) {
        pool.xs.push_back(x);
        pool.points.push_back(p);
    }
    return pool;
}

// The ring with every pool vertex that lies inside one of its edges inserted, so that shared
// boundaries carry the same vertices on both sides.
std::vector<Vec2> conformRing(const Polygon& ring, const std::vector<const VertexPool*>& pools) {
    std::vector<Vec2> result;
    for (auto e = ring.edges_begin(); e != ring.edges_end(); ++e) {
        const Point& p = e->source();
        const Point& q = e->target();
        result.push_back(toVec(p));
        const double lo = std::min(toDouble(p.x()), toDouble(q.x())) - 1e-9;
        const double hi = std::max(toDouble(p.x()), toDouble(q.x())) + 1e-9;
        std::vector<Point> inside;
        for (const VertexPool* pool : pools)
            for (auto it = std::lower_bound(pool->xs.begin(), pool->xs.end(), lo); it != pool->xs.end() && *it <= hi; ++it) {
                const Point& c = pool->points[static_cast<std::size_t>(it - pool->xs.begin())];
                if (CGAL::collinear(p, q, c) && CGAL::collinear_are_strictly_ordered_along_line(p, c, q)) inside.push_back(c);
            }
        std::sort(inside.begin(), inside.end(), [&](const Point& a, const Point& b) {
            return CGAL::compare_distance_to_point(p, a, b) == CGAL::SMALLER;
        });
        for (std::size_t i = 0; i < inside.size(); ++i)
            if (i == 0 || inside[i] != inside[i - 1]) result.push_back(toVec(inside[i]));
    }
    return result;
}

}  // namespace

WalkableSurface computeWalkableSurface(const Building& building, const BuildingGeometry& geometry,
                                       const WalkableSurfaceOptions& options, const WorkProgress& progress) {
    WalkableSurface surface;
    auto& diagnostics = surface.diagnostics;
    const double r = std::isfinite(options.clearance) ? std::max(0.0, options.clearance) : 0.0;
    const double headroom = std::isfinite(options.headroom) ? std::max(0.0, options.headroom) : 0.0;

    auto floorIndex = [&](const std::string& id) -> std::optional<std::size_t> {
        for (std::size_t i = 0; i < building.floors.size(); ++i)
            if (building.floors[i].id == id) return i;
        return std::nullopt;
    };

    // Stairs first: every floor needs their footprints.
    std::vector<StairWork> stairs;
    for (std::size_t s = 0; s < building.stairs.size(); ++s) {
        const Stair& stair = building.stairs[s];
        const std::string pointer = "/stairs/" + std::to_string(s);
        const auto lower = floorIndex(stair.lowerFloor);
        const auto upper = floorIndex(stair.upperFloor);
        if (!lower || !upper) {
            diagnostics.push_back({Severity::Error, "stair-unknown-floor", stair.id, pointer, 0, 0,
                                   "stair '" + stair.id + "' refers to a floor that does not exist; it is left out",
                                   "set lowerFloor and upperFloor to ids of existing floors"});
            continue;
        }
        StairWork work{&stair, s, *lower, *upper,
                       detail::stairQuadShapes(stair, building.floors[*lower].elevation, pointer, diagnostics)};
        if (work.quads.empty()) continue;
        const double rise = building.floors[*upper].elevation - building.floors[*lower].elevation;
        const double start = work.quads.front().corners[0].z - building.floors[*lower].elevation;
        const double end = work.quads.back().corners[1].z - building.floors[*lower].elevation;
        if (std::abs(start) > kStairHeightTolerance || std::abs(end - rise) > kStairHeightTolerance)
            diagnostics.push_back({Severity::Warning, "stair-height-mismatch", stair.id, pointer, 0, 0,
                                   "stair '" + stair.id + "' runs from z " + std::to_string(start) + " to " + std::to_string(end) +
                                       " m but its floors are " + std::to_string(rise) + " m apart; an end that misses its floor is not joined",
                                   "start the first quad at z 0 and end the last at the upper floor's height above the lower floor"});
        for (std::size_t q = 0; q < work.quads.size(); ++q)
            if (!quadPolygon(work.quads[q]).is_simple()) {
                diagnostics.push_back({Severity::Error, "stair-quad-degenerate", stair.id, pointer + "/quads/" + std::to_string(q), 0, 0,
                                       "stair quad " + std::to_string(q) + " folds over itself after joining; the stair is left out",
                                       "make adjacent quads turn by less than 120°"});
                work.quads.clear();
                break;
            }
        if (!work.quads.empty()) stairs.push_back(std::move(work));
    }

    std::vector<FloorWork> floors(building.floors.size());
    for (std::size_t fi = 0; fi < building.floors.size(); ++fi) {
        const Floor& floor = building.floors[fi];
        const std::string floorPointer = "/floors/" + std::to_string(fi);
        FloorWork& work = floors[fi];
        // The floors take all but the last 5 % (stair ends, shared boundaries).
        const double floorCount = static_cast<double>(building.floors.size());
        const WorkProgress floorProgress = progress.part(0.95 * static_cast<double>(fi) / floorCount,
                                                         0.95 * static_cast<double>(fi + 1) / floorCount);

        // Slab: add polygons minus remove polygons.
        std::vector<Polygon> adds, removes, outdoorAdds;
        std::vector<std::pair<const FloorPolygon*, Polygon>> addPolygons;
        for (std::size_t p = 0; p < floor.polygons.size(); ++p) {
            const FloorPolygon& polygon = floor.polygons[p];
            auto exact = makePolygon(polygon.points);
            if (!exact) {
                diagnostics.push_back({Severity::Warning, "polygon-degenerate", polygon.id, floorPointer + "/polygons/" + std::to_string(p), 0, 0,
                                       "floor polygon '" + polygon.id + "' is not a simple polygon with an area; it is left out of the walkable surface",
                                       "remove self-intersections and repeated points"});
                continue;
            }
            if (polygon.role == PolygonRole::Add) {
                adds.push_back(*exact);
                addPolygons.emplace_back(&polygon, *exact);
            } else {
                removes.push_back(*exact);
            }
        }
        PolygonSet slab = joined(adds);
        if (!removes.empty()) slab.difference(joined(removes));

        // Obstacles: walls (joined footprints), non-walkable rooms, elevator shafts.
        const FloorFootprints& footprints = floorFootprints(geometry, building, fi);
        std::vector<std::pair<std::size_t, Polygon>> wallPolygons;
        for (const WallFootprint& footprint : footprints.walls)
            if (auto exact = makePolygon(footprint.outline)) wallPolygons.emplace_back(footprint.wallIndex, *exact);
        std::vector<Polygon> obstacleList, roomObstacles, shafts, servedShafts;
        std::vector<const Elevator*> servedElevators;
        for (const auto& [index, polygon] : wallPolygons) obstacleList.push_back(polygon);
        for (std::size_t ri = 0; ri < floor.rooms.size(); ++ri) {
            const Room& room = floor.rooms[ri];
            if (room.walkable) continue;
            if (auto exact = makePolygon(room.points)) {
                obstacleList.push_back(*exact);
                roomObstacles.push_back(*exact);
            } else {
                diagnostics.push_back({Severity::Warning, "room-degenerate", room.id, floorPointer + "/rooms/" + std::to_string(ri), 0, 0,
                                       "non-walkable room '" + room.id + "' is not a simple polygon; it does not block the walkable surface",
                                       "remove self-intersections and repeated points"});
            }
        }
        for (std::size_t ei = 0; ei < building.elevators.size(); ++ei) {
            const Elevator& elevator = building.elevators[ei];
            if (!shaftPasses(building, elevator, floor)) continue;
            auto exact = makePolygon(elevator.shaft);
            if (!exact) {
                if (servesFloor(elevator, floor))
                    diagnostics.push_back({Severity::Warning, "elevator-shaft-degenerate", elevator.id, "/elevators/" + std::to_string(ei), 0, 0,
                                           "elevator '" + elevator.id + "' has no simple shaft polygon; it is left out",
                                           "draw the shaft as a simple polygon"});
                continue;
            }
            shafts.push_back(*exact);
            // A served shaft is walkable ground (its cabin), so it must not erode the floor
            // around it: drawn without walls, the cabin would be cut off by the clearance.
            if (servesFloor(elevator, floor)) {
                servedShafts.push_back(*exact);
                servedElevators.push_back(&elevator);
            } else {
                obstacleList.push_back(*exact);
            }
        }
        const PolygonSet obstacles = joined(obstacleList);
        const PolygonSet shaftSet = joined(shafts);

        // Stair footprints: the lower floor gives its whole area to the stair; any other floor
        // loses the part within `headroom` of the stair's height.
        std::vector<Polygon> stairCuts;
        for (const StairWork& stair : stairs) {
            for (const detail::StairQuadShape& quad : stair.quads) {
                if (stair.lowerFloor == fi) {
                    stairCuts.push_back(quadPolygon(quad));
                    continue;
                }
                if (auto band = bandPolygon(quad, floor.elevation - headroom, floor.elevation + headroom)) {
                    stairCuts.push_back(*band);
                    PolygonSet covered = slab;
                    covered.intersection(*band);
                    const bool above = stair.upperFloor != fi && quad.corners[0].z > floor.elevation;
                    if (stair.upperFloor != fi && area(covered) > kMinRegionArea)
                        diagnostics.push_back({Severity::Info, above ? "floor-under-stair" : "stair-under-slab", stair.stair->id,
                                               "/stairs/" + std::to_string(stair.index), 0, 0,
                                               "floor '" + floor.id + "' is less than the headroom " + (above ? "below" : "above") +
                                                   " stair '" + stair.stair->id + "'; that part of the floor is not walkable",
                                               above ? "" : "cut the stairwell out of the floor with a remove polygon"});
                }
            }
        }
        const PolygonSet stairCut = joined(stairCuts);

        // Free space, with the stair openings and served shafts filled so that they do not erode
        // the floor; the cabins are taken out again after erosion and become their own regions.
        PolygonSet fill = slab;
        if (!stairCuts.empty()) fill.join(stairCut);
        const PolygonSet servedShaftSet = joined(servedShafts);
        if (!servedShafts.empty()) fill.join(servedShaftSet);
        PolygonSet free = fill;
        if (!obstacleList.empty()) free.difference(obstacles);
        PolygonSet eroded = erode(free, r);
        if (!servedShafts.empty()) eroded.difference(servedShaftSet);
        floorProgress.checkpoint(0.3);

        // Door openings.
        std::vector<Polygon> otherWallsBuffer;
        PolygonSet doorsSoFar;
        std::vector<ExactRegion> doorRegions;
        PolygonSet doorReach = slab;
        if (!servedShafts.empty()) doorReach.join(servedShaftSet);
        PolygonSet erodedPlusElevators = eroded;
        if (!servedShafts.empty()) erodedPlusElevators.join(servedShaftSet);
        for (std::size_t wi = 0; wi < floor.walls.size(); ++wi) {
            floorProgress.checkpoint(0.3 + 0.5 * static_cast<double>(wi) / static_cast<double>(floor.walls.size()));
            const Wall& wall = floor.walls[wi];
            const double wallLength = distance(wall.start, wall.end);
            if (wall.doors.empty() || !isFinite(wall.start) || !isFinite(wall.end) || wallLength < 1e-6) continue;
            const Vec2 along = (wall.end - wall.start) * (1.0 / wallLength);
            const Vec2 across = perpendicularLeft(along);
            const double half = std::max(0.0, wall.thickness) / 2.0;
            // Only obstacles near this wall can cut its doors.
            const double reachOut = half + r + kDoorOverlap + 1e-3;
            const CGAL::Bbox_2 near(std::min(wall.start.x, wall.end.x) - reachOut, std::min(wall.start.y, wall.end.y) - reachOut,
                                    std::max(wall.start.x, wall.end.x) + reachOut, std::max(wall.start.y, wall.end.y) + reachOut);
            std::vector<Polygon> blockers;
            for (const Polygon& room : roomObstacles)
                if (CGAL::do_overlap(room.bbox(), near)) blockers.push_back(room);
            for (const auto& [index, polygon] : wallPolygons)
                if (index != wi && CGAL::do_overlap(polygon.bbox(), near)) blockers.push_back(polygon);
            const PolygonSet blockerSet = joined(blockers);
            // Crop the floor-wide sets to the wall's neighbourhood once: the per-door Booleans
            // then cost as much as the door, not as much as the floor.
            Polygon window;
            for (Vec2 p : {Vec2{near.xmin(), near.ymin()}, Vec2{near.xmax(), near.ymin()}, Vec2{near.xmax(), near.ymax()},
                           Vec2{near.xmin(), near.ymax()}})
                window.push_back(Point(p.x, p.y));
            PolygonSet localEroded = eroded;
            localEroded.intersection(window);
            PolygonSet localReach = doorReach;
            localReach.intersection(window);
            PolygonSet localWalkable = erodedPlusElevators;
            localWalkable.intersection(window);
            for (std::size_t di = 0; di < wall.doors.size(); ++di) {
                const Door& door = wall.doors[di];
                const std::string pointer = floorPointer + "/walls/" + std::to_string(wi) + "/doors/" + std::to_string(di);
                if (!std::isfinite(door.width) || !std::isfinite(door.offset)) continue;
                if (door.width < options.minDoorWidth) {
                    diagnostics.push_back({Severity::Warning, "door-too-narrow", door.id, pointer, 0, 0,
                                           "door '" + door.id + "' is " + std::to_string(door.width) + " m wide, less than " +
                                               std::to_string(options.minDoorWidth) + " m; it stays closed in the walkable surface",
                                           "widen the door or lower minDoorWidth"});
                    continue;
                }
                const double from = std::clamp(door.offset, 0.0, wallLength);
                const double to = std::clamp(door.offset + door.width, 0.0, wallLength);
                if (to - from < options.minDoorWidth) {
                    diagnostics.push_back({Severity::Warning, "door-outside-wall", door.id, pointer, 0, 0,
                                           "door '" + door.id + "' lies (partly) beyond the end of wall '" + wall.id + "'; too little of it is left to pass",
                                           "move the door inside the wall"});
                    continue;
                }
                PolygonSet opening(rectangle(wall.start, along, across, from, to, half + r + kDoorOverlap));
                opening.intersection(localReach);
                if (!blockers.empty()) opening.difference(blockerSet);
                if (!shafts.empty()) opening.difference(shaftSet);
                if (!stairCuts.empty()) opening.difference(stairCut);
                opening.difference(doorsSoFar);
                // The eroded floor keeps what it has: the opening only fills the gap through the
                // wall, so both share their boundary exactly (no centimetre steps to mesh).
                opening.difference(localEroded);
                // Which sides reach walkable ground?
                int sidesOpen = 0, sidesOutside = 0;
                for (double side : {-1.0, 1.0}) {
                    const Vec2 shifted = wall.start + across * (side * (half + (r + kDoorOverlap) / 2.0));
                    Polygon strip = rectangle(shifted, along, across, from, to, (r + kDoorOverlap) / 2.0);
                    PolygonSet reach = localWalkable;
                    reach.intersection(strip);
                    PolygonSet onSlab = localReach;
                    onSlab.intersection(strip);
                    if (area(reach) > 1e-6) ++sidesOpen;
                    else if (area(onSlab) < 1e-6) ++sidesOutside;
                }
                if (sidesOpen < 2) {
                    const bool outside = sidesOpen == 1 && sidesOutside == 1;
                    diagnostics.push_back({outside ? Severity::Info : Severity::Warning, outside ? "door-leads-outside" : "door-blocked",
                                           door.id, pointer, 0, 0,
                                           outside ? "door '" + door.id + "' leads off the floor polygons (an exit without an outdoor area)"
                                                   : "door '" + door.id + "' does not join walkable ground on both sides after erosion",
                                           outside ? "add an outdoor polygon in front of it if people walk there"
                                                   : "move the door or the obstacle behind it"});
                }
                doorsSoFar.join(opening);
                for (PolygonWH& piece : pieces(opening)) {
                    SurfaceRegion region{floor.id, SurfaceClass::Door, door.id, {}, floor.elevation, std::nullopt};
                    doorRegions.push_back({std::move(region), std::move(piece)});
                }
            }
        }

        // Floor and outdoor ground, one region per add polygon piece.
        PolygonSet ground = eroded;
        if (!stairCuts.empty()) ground.difference(stairCut);
        PolygonSet claimed;
        for (std::size_t ai = 0; ai < addPolygons.size(); ++ai) {
            floorProgress.checkpoint(0.8 + 0.15 * static_cast<double>(ai) / static_cast<double>(addPolygons.size()));
            const auto& [polygon, exact] = addPolygons[ai];
            PolygonSet part = ground;
            part.intersection(exact);
            part.difference(claimed);
            claimed.join(exact);
            for (PolygonWH& piece : pieces(part)) {
                SurfaceRegion region{floor.id, polygon->outdoor ? SurfaceClass::Outdoor : SurfaceClass::Floor, polygon->id, {},
                                     floor.elevation, std::nullopt};
                work.regions.push_back({std::move(region), std::move(piece)});
            }
        }
        work.flatWalkable = ground;
        work.flatWalkable.join(doorsSoFar);
        for (ExactRegion& door : doorRegions) work.regions.push_back(std::move(door));

        // Stairs, ramps and escalators whose lower floor this is.
        for (const StairWork& stair : stairs) {
            if (stair.lowerFloor != fi) continue;
            for (const detail::StairQuadShape& quad : stair.quads) {
                SurfaceClass surfaceClass = quad.sloped ? SurfaceClass::Stair : SurfaceClass::Landing;
                if (stair.stair->kind == StairKind::Escalator) surfaceClass = SurfaceClass::Escalator;
                else if (stair.stair->kind == StairKind::Ramp && quad.sloped) surfaceClass = SurfaceClass::Ramp;
                SurfaceRegion region{floor.id, surfaceClass, stair.stair->id, {}, std::min(quad.corners[0].z, quad.corners[1].z),
                                     std::nullopt};
                if (quad.sloped) region.slope = quad.corners;
                work.regions.push_back({std::move(region), PolygonWH(quadPolygon(quad))});
            }
        }

        // Elevator cabins on the floors they serve.
        for (std::size_t e = 0; e < servedElevators.size(); ++e) {
            PolygonSet cabin(servedShafts[e]);
            for (const auto& [index, polygon] : wallPolygons) cabin.difference(polygon);
            if (!stairCuts.empty()) cabin.difference(stairCut);
            work.flatWalkable.join(cabin);
            for (PolygonWH& piece : pieces(cabin)) {
                SurfaceRegion region{floor.id, SurfaceClass::Elevator, servedElevators[e]->id, {}, floor.elevation, std::nullopt};
                work.regions.push_back({std::move(region), std::move(piece)});
            }
        }
        floorProgress.checkpoint(1.0);
    }

    // Stair ends: do they touch their floors?
    for (const StairWork& stair : stairs) {
        const detail::StairQuadShape& first = stair.quads.front();
        const detail::StairQuadShape& last = stair.quads.back();
        struct End {
            Vec2 a, b, outward;
            double z;
            std::size_t floor;
        };
        const Vec2 inFirst = xy(first.corners[1]) - xy(first.corners[0]);
        const Vec2 inLast = xy(last.corners[1]) - xy(last.corners[0]);
        const End ends[2] = {
            {xy(first.corners[0]), xy(first.corners[3]), inFirst * (-1.0 / length(inFirst)), first.corners[0].z, stair.lowerFloor},
            {xy(last.corners[1]), xy(last.corners[2]), inLast * (1.0 / length(inLast)), last.corners[1].z, stair.upperFloor}};
        for (const End& end : ends) {
            const Floor& floor = building.floors[end.floor];
            Polygon probe;
            for (Vec2 p : {end.a, end.b, end.b + end.outward * kJointProbeDepth, end.a + end.outward * kJointProbeDepth})
                probe.push_back(Point(p.x, p.y));
            if (probe.orientation() == CGAL::CLOCKWISE) probe.reverse_orientation();
            PolygonSet touch = floors[end.floor].flatWalkable;
            touch.intersection(probe);
            const bool connected = std::abs(end.z - floor.elevation) <= kStairHeightTolerance && area(touch) > 1e-6;
            surface.joints.push_back({stair.stair->id, floor.id, end.a, end.b, end.z, connected});
            if (!connected)
                diagnostics.push_back({Severity::Warning, "stair-end-unconnected", stair.stair->id, "/stairs/" + std::to_string(stair.index), 0, 0,
                                       "the " + std::string(end.floor == stair.lowerFloor ? "lower" : "upper") + " end of stair '" +
                                           stair.stair->id + "' touches no walkable ground of floor '" + floor.id + "'",
                                       "move the stair end onto the floor, out of walls and obstacles"});
        }
    }
    // Shared boundaries get the same vertices on both sides: within a floor, and between a
    // stair (kept with its lower floor) and its upper floor.
    std::vector<std::vector<const ExactRegion*>> poolMembers(floors.size());
    std::vector<std::optional<std::size_t>> arrivesAt;  // per region, flattened in floor order
    for (std::size_t fi = 0; fi < floors.size(); ++fi)
        for (const ExactRegion& region : floors[fi].regions) poolMembers[fi].push_back(&region);
    for (std::size_t fi = 0; fi < floors.size(); ++fi)
        for (const ExactRegion& region : floors[fi].regions) {
            std::optional<std::size_t> upper;
            if (region.region.slope || region.region.surfaceClass == SurfaceClass::Landing ||
                region.region.surfaceClass == SurfaceClass::Escalator)
                for (const StairWork& stair : stairs)
                    if (stair.stair->id == region.region.elementId && stair.upperFloor != fi) upper = stair.upperFloor;
            if (upper) poolMembers[*upper].push_back(&region);
            arrivesAt.push_back(upper);
        }
    std::vector<VertexPool> pools;
    for (const auto& members : poolMembers) pools.push_back(makePool(members));
    std::size_t flat = 0;
    for (std::size_t fi = 0; fi < floors.size(); ++fi) {
        progress.checkpoint(0.95 + 0.05 * static_cast<double>(fi) / static_cast<double>(floors.size()));
        for (ExactRegion& exact : floors[fi].regions) {
            std::vector<const VertexPool*> use{&pools[fi]};
            if (arrivesAt[flat]) use.push_back(&pools[*arrivesAt[flat]]);
            ++flat;
            SurfaceRegion region = exact.region;
            region.area.outer = conformRing(exact.shape.outer_boundary(), use);
            for (auto h = exact.shape.holes_begin(); h != exact.shape.holes_end(); ++h)
                region.area.holes.push_back(conformRing(*h, use));
            surface.regions.push_back(std::move(region));
        }
    }
    return surface;
}

WalkableSurface computeWalkableSurface(const Building& building, const WalkableSurfaceOptions& options,
                                       const WorkProgress& progress) {
    return computeWalkableSurface(building, computeBuildingGeometry(building), options, progress);
}

}  // namespace libfloor
