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

Vec2 lerp(Vec2 a, Vec2 b, double t) { return a + (b - a) * t; }

// The part of a quad whose height lies strictly between zLow and zHigh, as a ring (empty when
// there is none). Heights vary along the quad only (the start and end edges are level).
std::vector<Vec2> stairQuadBand(const detail::StairQuadShape& quad, double zLow, double zHigh) {
    const double z0 = quad.corners[0].z;
    const double z1 = quad.corners[1].z;
    const Vec2 p0 = xy(quad.corners[0]), p1 = xy(quad.corners[1]), p2 = xy(quad.corners[2]), p3 = xy(quad.corners[3]);
    if (std::abs(z1 - z0) < 1e-9) {
        if (z0 > zLow && z0 < zHigh) return {p0, p1, p2, p3};
        return {};
    }
    double u0 = (zLow - z0) / (z1 - z0);
    double u1 = (zHigh - z0) / (z1 - z0);
    if (u0 > u1) std::swap(u0, u1);
    u0 = std::clamp(u0, 0.0, 1.0);
    u1 = std::clamp(u1, 0.0, 1.0);
    if (u1 - u0 < 1e-9) return {};
    return {lerp(p0, p1, u0), lerp(p0, p1, u1), lerp(p3, p2, u1), lerp(p3, p2, u0)};
}

std::optional<Polygon> bandPolygon(const detail::StairQuadShape& quad, double zLow, double zHigh) {
    const std::vector<Vec2> ring = stairQuadBand(quad, zLow, zHigh);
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

// The steps of computeWalkableSurface, in the order it runs them.

// The clearance and headroom as used: not negative, 0 when not finite.
struct SurfaceLimits {
    double clearance = 0.0;
    double headroom = 0.0;
    double minDoorWidth = 0.0;
};

SurfaceLimits surfaceLimits(const WalkableSurfaceOptions& options) {
    return {std::isfinite(options.clearance) ? std::max(0.0, options.clearance) : 0.0,
            std::isfinite(options.headroom) ? std::max(0.0, options.headroom) : 0.0, options.minDoorWidth};
}

std::optional<std::size_t> floorIndexOf(const Building& building, const std::string& id) {
    for (std::size_t i = 0; i < building.floors.size(); ++i)
        if (building.floors[i].id == id) return i;
    return std::nullopt;
}

// Step 1: the quads of every stair, ramp and escalator, checked. A stair with an unknown floor
// or a folded quad is left out; one whose ends miss its floors' heights is kept with a warning.
std::vector<StairWork> stairShapes(const Building& building, std::vector<Diagnostic>& diagnostics) {
    std::vector<StairWork> stairs;
    for (std::size_t s = 0; s < building.stairs.size(); ++s) {
        const Stair& stair = building.stairs[s];
        const std::string pointer = "/stairs/" + std::to_string(s);
        const auto lower = floorIndexOf(building, stair.lowerFloor);
        const auto upper = floorIndexOf(building, stair.upperFloor);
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
    return stairs;
}

// The floor's slab: its add polygons minus its remove polygons.
struct Slab {
    PolygonSet area;
    std::vector<std::pair<const FloorPolygon*, Polygon>> addPolygons;  // in file order: each becomes ground regions
};

Slab floorSlab(const Floor& floor, const std::string& floorPointer, std::vector<Diagnostic>& diagnostics) {
    Slab slab;
    std::vector<Polygon> adds, removes;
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
            slab.addPolygons.emplace_back(&polygon, *exact);
        } else {
            removes.push_back(*exact);
        }
    }
    slab.area = joined(adds);
    if (!removes.empty()) slab.area.difference(joined(removes));
    return slab;
}

// What stands on the floor: walls (their joined footprints), non-walkable rooms, elevator shafts.
struct Obstacles {
    std::vector<std::pair<std::size_t, Polygon>> walls;  // wall index, footprint piece
    std::vector<Polygon> rooms;                          // the non-walkable rooms
    std::vector<Polygon> shafts;                         // every shaft passing the floor
    // Shafts of the elevators stopping here: their cabins are walkable, so they are no obstacle.
    std::vector<Polygon> servedShafts;
    std::vector<const Elevator*> servedElevators;  // by servedShafts
    bool any = false;     // `blocking` is not empty
    PolygonSet blocking;  // walls, rooms and the shafts not served
    PolygonSet shaftSet;
    PolygonSet servedShaftSet;
};

Obstacles floorObstacles(const Building& building, const Floor& floor, const std::string& floorPointer,
                         const FloorFootprints& footprints, std::vector<Diagnostic>& diagnostics) {
    Obstacles obstacles;
    for (const WallFootprint& footprint : footprints.walls)
        if (auto exact = makePolygon(footprint.outline)) obstacles.walls.emplace_back(footprint.wallIndex, *exact);
    std::vector<Polygon> blocking;
    for (const auto& [index, polygon] : obstacles.walls) blocking.push_back(polygon);
    for (std::size_t ri = 0; ri < floor.rooms.size(); ++ri) {
        const Room& room = floor.rooms[ri];
        if (room.walkable) continue;
        if (auto exact = makePolygon(room.points)) {
            blocking.push_back(*exact);
            obstacles.rooms.push_back(*exact);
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
        obstacles.shafts.push_back(*exact);
        // A served shaft is walkable ground (its cabin), so it must not erode the floor
        // around it: drawn without walls, the cabin would be cut off by the clearance.
        if (servesFloor(elevator, floor)) {
            obstacles.servedShafts.push_back(*exact);
            obstacles.servedElevators.push_back(&elevator);
        } else {
            blocking.push_back(*exact);
        }
    }
    obstacles.any = !blocking.empty();
    obstacles.blocking = joined(blocking);
    obstacles.shaftSet = joined(obstacles.shafts);
    obstacles.servedShaftSet = joined(obstacles.servedShafts);
    return obstacles;
}

// Stair footprints on a floor: the lower floor gives its whole area to the stair; any other
// floor loses the part within `headroom` of the stair's height.
struct StairCuts {
    std::vector<Polygon> polygons;
    PolygonSet set;
};

StairCuts stairCuts(const Floor& floor, std::size_t fi, const std::vector<StairWork>& stairs, const PolygonSet& slab,
                    double headroom, std::vector<Diagnostic>& diagnostics) {
    StairCuts cuts;
    for (const StairWork& stair : stairs) {
        for (const detail::StairQuadShape& quad : stair.quads) {
            if (stair.lowerFloor == fi) {
                cuts.polygons.push_back(quadPolygon(quad));
                continue;
            }
            if (auto band = bandPolygon(quad, floor.elevation - headroom, floor.elevation + headroom)) {
                cuts.polygons.push_back(*band);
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
    cuts.set = joined(cuts.polygons);
    return cuts;
}

// The free space eroded by the clearance. Stair openings and served shafts are filled first so
// that they do not erode the floor around them; the cabins are taken out again after erosion
// and become their own regions.
PolygonSet erodedFloor(const PolygonSet& slab, const Obstacles& obstacles, const StairCuts& cuts, double clearance) {
    PolygonSet fill = slab;
    if (!cuts.polygons.empty()) fill.join(cuts.set);
    if (!obstacles.servedShafts.empty()) fill.join(obstacles.servedShaftSet);
    PolygonSet free = fill;
    if (obstacles.any) free.difference(obstacles.blocking);
    PolygonSet eroded = erode(free, clearance);
    if (!obstacles.servedShafts.empty()) eroded.difference(obstacles.servedShaftSet);
    return eroded;
}

// The floor-wide sets door openings are cut from.
struct DoorGround {
    const PolygonSet& eroded;
    PolygonSet reach;     // the slab and the served shafts: an opening stays on them
    PolygonSet walkable;  // the eroded floor and the served shafts: what a door's sides must reach
};

DoorGround doorGround(const PolygonSet& slab, const PolygonSet& eroded, const Obstacles& obstacles) {
    DoorGround ground{eroded, slab, eroded};
    if (!obstacles.servedShafts.empty()) ground.reach.join(obstacles.servedShaftSet);
    if (!obstacles.servedShafts.empty()) ground.walkable.join(obstacles.servedShaftSet);
    return ground;
}

// One wall with doors: its frame, the obstacles near it, and the door ground cropped to its
// neighbourhood, so that the per-door Booleans cost as much as the door, not as the floor.
struct WallSurroundings {
    const Wall* wall = nullptr;
    std::size_t index = 0;
    double length = 0.0;
    Vec2 along;
    Vec2 across;
    double half = 0.0;  // half the wall's thickness
    std::vector<Polygon> blockers;
    PolygonSet blockerSet;
    PolygonSet eroded;
    PolygonSet reach;
    PolygonSet walkable;
};

// Nothing when the wall has no doors or no usable axis.
std::optional<WallSurroundings> wallSurroundings(const Floor& floor, std::size_t wi, const Obstacles& obstacles,
                                                 const DoorGround& ground, double clearance) {
    const Wall& wall = floor.walls[wi];
    const double wallLength = distance(wall.start, wall.end);
    if (wall.doors.empty() || !isFinite(wall.start) || !isFinite(wall.end) || wallLength < 1e-6) return std::nullopt;
    WallSurroundings s;
    s.wall = &wall;
    s.index = wi;
    s.length = wallLength;
    s.along = (wall.end - wall.start) * (1.0 / wallLength);
    s.across = perpendicularLeft(s.along);
    s.half = std::max(0.0, wall.thickness) / 2.0;
    // Only obstacles near this wall can cut its doors.
    const double reachOut = s.half + clearance + kDoorOverlap + 1e-3;
    const CGAL::Bbox_2 near(std::min(wall.start.x, wall.end.x) - reachOut, std::min(wall.start.y, wall.end.y) - reachOut,
                            std::max(wall.start.x, wall.end.x) + reachOut, std::max(wall.start.y, wall.end.y) + reachOut);
    for (const Polygon& room : obstacles.rooms)
        if (CGAL::do_overlap(room.bbox(), near)) s.blockers.push_back(room);
    for (const auto& [index, polygon] : obstacles.walls)
        if (index != wi && CGAL::do_overlap(polygon.bbox(), near)) s.blockers.push_back(polygon);
    s.blockerSet = joined(s.blockers);
    Polygon window;
    for (Vec2 p : {Vec2{near.xmin(), near.ymin()}, Vec2{near.xmax(), near.ymin()}, Vec2{near.xmax(), near.ymax()},
                   Vec2{near.xmin(), near.ymax()}})
        window.push_back(Point(p.x, p.y));
    s.eroded = ground.eroded;
    s.eroded.intersection(window);
    s.reach = ground.reach;
    s.reach.intersection(window);
    s.walkable = ground.walkable;
    s.walkable.intersection(window);
    return s;
}

// The door regions of a floor and their union.
struct DoorOpenings {
    PolygonSet area;
    std::vector<ExactRegion> regions;
};

// One door's opening through its wall, added to `doors`; a door too narrow or beyond its wall
// stays closed, one that reaches walkable ground on fewer than two sides is reported.
void openDoor(const Floor& floor, const WallSurroundings& wall, const Door& door, const std::string& pointer,
              const Obstacles& obstacles, const StairCuts& cuts, const SurfaceLimits& limits, DoorOpenings& doors,
              std::vector<Diagnostic>& diagnostics) {
    const double r = limits.clearance;
    if (!std::isfinite(door.width) || !std::isfinite(door.offset)) return;
    if (door.width < limits.minDoorWidth) {
        diagnostics.push_back({Severity::Warning, "door-too-narrow", door.id, pointer, 0, 0,
                               "door '" + door.id + "' is " + std::to_string(door.width) + " m wide, less than " +
                                   std::to_string(limits.minDoorWidth) + " m; it stays closed in the walkable surface",
                               "widen the door or lower minDoorWidth"});
        return;
    }
    const double from = std::clamp(door.offset, 0.0, wall.length);
    const double to = std::clamp(door.offset + door.width, 0.0, wall.length);
    if (to - from < limits.minDoorWidth) {
        diagnostics.push_back({Severity::Warning, "door-outside-wall", door.id, pointer, 0, 0,
                               "door '" + door.id + "' lies (partly) beyond the end of wall '" + wall.wall->id + "'; too little of it is left to pass",
                               "move the door inside the wall"});
        return;
    }
    const Vec2 start = wall.wall->start;
    PolygonSet opening(rectangle(start, wall.along, wall.across, from, to, wall.half + r + kDoorOverlap));
    opening.intersection(wall.reach);
    if (!wall.blockers.empty()) opening.difference(wall.blockerSet);
    if (!obstacles.shafts.empty()) opening.difference(obstacles.shaftSet);
    if (!cuts.polygons.empty()) opening.difference(cuts.set);
    opening.difference(doors.area);
    // The eroded floor keeps what it has: the opening only fills the gap through the wall, so
    // both share their boundary exactly (no centimetre steps to mesh).
    opening.difference(wall.eroded);
    // Which sides reach walkable ground?
    int sidesOpen = 0, sidesOutside = 0;
    for (double side : {-1.0, 1.0}) {
        const Vec2 shifted = start + wall.across * (side * (wall.half + (r + kDoorOverlap) / 2.0));
        Polygon strip = rectangle(shifted, wall.along, wall.across, from, to, (r + kDoorOverlap) / 2.0);
        PolygonSet reach = wall.walkable;
        reach.intersection(strip);
        PolygonSet onSlab = wall.reach;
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
    doors.area.join(opening);
    for (PolygonWH& piece : pieces(opening)) {
        SurfaceRegion region{floor.id, SurfaceClass::Door, door.id, {}, floor.elevation, std::nullopt};
        doors.regions.push_back({std::move(region), std::move(piece)});
    }
}

// Every door of the floor, in wall order: earlier doors keep what they took.
DoorOpenings doorOpenings(const Floor& floor, const std::string& floorPointer, const DoorGround& ground,
                          const Obstacles& obstacles, const StairCuts& cuts, const SurfaceLimits& limits,
                          const WorkProgress& progress, std::vector<Diagnostic>& diagnostics) {
    DoorOpenings doors;
    for (std::size_t wi = 0; wi < floor.walls.size(); ++wi) {
        progress.checkpoint(static_cast<double>(wi) / static_cast<double>(floor.walls.size()));
        const std::optional<WallSurroundings> wall = wallSurroundings(floor, wi, obstacles, ground, limits.clearance);
        if (!wall) continue;
        for (std::size_t di = 0; di < wall->wall->doors.size(); ++di)
            openDoor(floor, *wall, wall->wall->doors[di],
                     floorPointer + "/walls/" + std::to_string(wi) + "/doors/" + std::to_string(di), obstacles, cuts, limits,
                     doors, diagnostics);
    }
    return doors;
}

// Floor and outdoor ground, one region per piece of each add polygon (an earlier polygon keeps
// what it shares with a later one). Returns the ground they were cut from.
PolygonSet groundRegions(const Floor& floor, const Slab& slab, const PolygonSet& eroded, const StairCuts& cuts,
                         const WorkProgress& progress, std::vector<ExactRegion>& regions) {
    PolygonSet ground = eroded;
    if (!cuts.polygons.empty()) ground.difference(cuts.set);
    PolygonSet claimed;
    for (std::size_t ai = 0; ai < slab.addPolygons.size(); ++ai) {
        progress.checkpoint(static_cast<double>(ai) / static_cast<double>(slab.addPolygons.size()));
        const auto& [polygon, exact] = slab.addPolygons[ai];
        PolygonSet part = ground;
        part.intersection(exact);
        part.difference(claimed);
        claimed.join(exact);
        for (PolygonWH& piece : pieces(part)) {
            SurfaceRegion region{floor.id, polygon->outdoor ? SurfaceClass::Outdoor : SurfaceClass::Floor, polygon->id, {},
                                 floor.elevation, std::nullopt};
            regions.push_back({std::move(region), std::move(piece)});
        }
    }
    return ground;
}

// The quads of the stairs, ramps and escalators whose lower floor this is, one region each.
void stairRegions(const Floor& floor, std::size_t fi, const std::vector<StairWork>& stairs, std::vector<ExactRegion>& regions) {
    for (const StairWork& stair : stairs) {
        if (stair.lowerFloor != fi) continue;
        for (const detail::StairQuadShape& quad : stair.quads) {
            SurfaceClass surfaceClass = quad.sloped ? SurfaceClass::Stair : SurfaceClass::Landing;
            if (stair.stair->kind == StairKind::Escalator) surfaceClass = SurfaceClass::Escalator;
            else if (stair.stair->kind == StairKind::Ramp && quad.sloped) surfaceClass = SurfaceClass::Ramp;
            SurfaceRegion region{floor.id, surfaceClass, stair.stair->id, {}, std::min(quad.corners[0].z, quad.corners[1].z),
                                 std::nullopt};
            if (quad.sloped) region.slope = quad.corners;
            regions.push_back({std::move(region), PolygonWH(quadPolygon(quad))});
        }
    }
}

// The cabins of the elevators serving the floor: their shafts without walls and stairs.
void cabinRegions(const Floor& floor, const Obstacles& obstacles, const StairCuts& cuts, FloorWork& work) {
    for (std::size_t e = 0; e < obstacles.servedElevators.size(); ++e) {
        PolygonSet cabin(obstacles.servedShafts[e]);
        for (const auto& [index, polygon] : obstacles.walls) cabin.difference(polygon);
        if (!cuts.polygons.empty()) cabin.difference(cuts.set);
        work.flatWalkable.join(cabin);
        for (PolygonWH& piece : pieces(cabin)) {
            SurfaceRegion region{floor.id, SurfaceClass::Elevator, obstacles.servedElevators[e]->id, {}, floor.elevation,
                                 std::nullopt};
            work.regions.push_back({std::move(region), std::move(piece)});
        }
    }
}

// Step 2, per floor: its regions in their order (floor and outdoor ground, doors, stairs,
// cabins) and the flat ground a stair end must touch.
FloorWork floorSurface(const Building& building, std::size_t fi, const FloorFootprints& footprints,
                       const std::vector<StairWork>& stairs, const SurfaceLimits& limits, const WorkProgress& progress,
                       std::vector<Diagnostic>& diagnostics) {
    const Floor& floor = building.floors[fi];
    const std::string floorPointer = "/floors/" + std::to_string(fi);
    const Slab slab = floorSlab(floor, floorPointer, diagnostics);
    const Obstacles obstacles = floorObstacles(building, floor, floorPointer, footprints, diagnostics);
    const StairCuts cuts = stairCuts(floor, fi, stairs, slab.area, limits.headroom, diagnostics);
    const PolygonSet eroded = erodedFloor(slab.area, obstacles, cuts, limits.clearance);
    progress.checkpoint(0.3);
    // Doors bridge the gap the erosion left in their walls.
    DoorOpenings doors = doorOpenings(floor, floorPointer, doorGround(slab.area, eroded, obstacles), obstacles, cuts, limits,
                                      progress.part(0.3, 0.8), diagnostics);
    FloorWork work;
    work.flatWalkable = groundRegions(floor, slab, eroded, cuts, progress.part(0.8, 0.95), work.regions);
    work.flatWalkable.join(doors.area);
    for (ExactRegion& door : doors.regions) work.regions.push_back(std::move(door));
    stairRegions(floor, fi, stairs, work.regions);
    cabinRegions(floor, obstacles, cuts, work);
    progress.checkpoint(1.0);
    return work;
}

// Step 3: where each stair end meets its floor, and whether walkable ground of that floor
// touches it there (a probe 2 cm deep beyond the end).
std::vector<SurfaceJoint> stairJoints(const Building& building, const std::vector<StairWork>& stairs,
                                      const std::vector<FloorWork>& floors, std::vector<Diagnostic>& diagnostics) {
    std::vector<SurfaceJoint> joints;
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
            joints.push_back({stair.stair->id, floor.id, end.a, end.b, end.z, connected});
            if (!connected)
                diagnostics.push_back({Severity::Warning, "stair-end-unconnected", stair.stair->id, "/stairs/" + std::to_string(stair.index), 0, 0,
                                       "the " + std::string(end.floor == stair.lowerFloor ? "lower" : "upper") + " end of stair '" +
                                           stair.stair->id + "' touches no walkable ground of floor '" + floor.id + "'",
                                       "move the stair end onto the floor, out of walls and obstacles"});
        }
    }
    return joints;
}

// Step 4: the regions as doubles, in floor order, with shared boundaries carrying the same
// vertices on both sides: within a floor, and between a stair (kept with its lower floor) and
// its upper floor.
std::vector<SurfaceRegion> conformedRegions(const std::vector<FloorWork>& floors, const std::vector<StairWork>& stairs,
                                            const WorkProgress& progress) {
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
    std::vector<SurfaceRegion> regions;
    std::size_t flat = 0;
    for (std::size_t fi = 0; fi < floors.size(); ++fi) {
        progress.checkpoint(static_cast<double>(fi) / static_cast<double>(floors.size()));
        for (const ExactRegion& exact : floors[fi].regions) {
            std::vector<const VertexPool*> use{&pools[fi]};
            if (arrivesAt[flat]) use.push_back(&pools[*arrivesAt[flat]]);
            ++flat;
            SurfaceRegion region = exact.region;
            region.area.outer = conformRing(exact.shape.outer_boundary(), use);
            for (auto h = exact.shape.holes_begin(); h != exact.shape.holes_end(); ++h)
                region.area.holes.push_back(conformRing(*h, use));
            regions.push_back(std::move(region));
        }
    }
    return regions;
}

}  // namespace

WalkableSurface computeWalkableSurface(const Building& building, const BuildingGeometry& geometry,
                                       const WalkableSurfaceOptions& options, const WorkProgress& progress) {
    WalkableSurface surface;
    const SurfaceLimits limits = surfaceLimits(options);
    // Stairs first: every floor needs their footprints.
    const std::vector<StairWork> stairs = stairShapes(building, surface.diagnostics);
    // The floors take all but the last 5 % of the work (stair ends, shared boundaries).
    std::vector<FloorWork> floors;
    const double floorCount = static_cast<double>(building.floors.size());
    for (std::size_t fi = 0; fi < building.floors.size(); ++fi)
        floors.push_back(floorSurface(building, fi, floorFootprints(geometry, building, fi), stairs, limits,
                                      progress.part(0.95 * static_cast<double>(fi) / floorCount,
                                                    0.95 * static_cast<double>(fi + 1) / floorCount),
                                      surface.diagnostics));
    // Only now can a stair end see the floor ground it should meet.
    surface.joints = stairJoints(building, stairs, floors, surface.diagnostics);
    surface.regions = conformedRegions(floors, stairs, progress.part(0.95, 1.0));
    return surface;
}

WalkableSurface computeWalkableSurface(const Building& building, const WalkableSurfaceOptions& options,
                                       const WorkProgress& progress) {
    return computeWalkableSurface(building, computeBuildingGeometry(building), options, progress);
}

}  // namespace libfloor
