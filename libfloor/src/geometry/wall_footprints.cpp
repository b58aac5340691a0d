// SPDX-License-Identifier: GPL-3.0-or-later
#include <libfloor/geometry/wall_footprints.hpp>

#include "geometry/planar.hpp"
#include "geometry/polygon_booleans.hpp"
#include "geometry/triangulation.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>

namespace libfloor {
namespace {

using detail::Ring;

constexpr double kJoinTolerance = 1e-3;    // m: endpoints this close are one join point
constexpr double kMiterLimit = 3.0;        // outer miter corners reach at most this many thicknesses
constexpr double kStraightCosine = 0.99984769515;  // cos 1°: "opposite" for a straight pair
constexpr double kButtMinSine = 0.17364817766;     // sin 10°: flatter T/through joins are mitered or left to the Boolean pass
constexpr double kPieceMinArea = 1e-8;     // m²: smaller leftovers of the Boolean pass are dropped
constexpr double kMergeDistance = 1e-8;    // m: footprint points this close are one point

// Drops points that lie on the straight line through their neighbours (within `tolerance`),
// which also removes the tips of spikes thinner than `tolerance`.
Ring withoutCollinearPoints(const Ring& ring, double tolerance) {
    Ring result = ring;
    bool removed = true;
    while (removed && result.size() > 3) {
        removed = false;
        for (std::size_t i = 0; i < result.size() && result.size() > 3; ++i) {
            const Vec2 previous = result[(i + result.size() - 1) % result.size()];
            const Vec2 next = result[(i + 1) % result.size()];
            // The height of the triangle previous–point–next over its longest side: tiny both
            // for a point on the line between its neighbours and for the tip of a hair-thin spike.
            const double longest = std::max({distance(previous, result[i]), distance(result[i], next), distance(previous, next)});
            const double height = longest > 0.0 ? std::abs(cross(result[i] - previous, next - previous)) / longest : 0.0;
            if (height <= tolerance) {
                result.erase(result.begin() + static_cast<std::ptrdiff_t>(i));
                removed = true;
            }
        }
    }
    return result;
}

// A wall's centre line after snapping its endpoints to join points.
struct WallAxis {
    bool usable = false;
    Vec2 start;
    Vec2 end;
    Vec2 direction;  // unit, start → end
    double halfThickness = 0.0;
    double length = 0.0;
};

// One end of one wall, seen from the join point: `outgoing` points into the wall.
struct WallEnd {
    std::size_t wall = 0;
    bool atEnd = false;
    Vec2 point;
    Vec2 outgoing;
    double halfThickness = 0.0;
    double length = 0.0;
    std::size_t id() const { return wall * 2 + (atEnd ? 1 : 0); }
    Vec2 leftNormal() const { return perpendicularLeft(outgoing); }
    Vec2 leftLinePoint() const { return point + leftNormal() * halfThickness; }
    Vec2 rightLinePoint() const { return point - leftNormal() * halfThickness; }
};

WallEnd wallEnd(const std::vector<WallAxis>& axes, std::size_t wall, bool atEnd) {
    const WallAxis& axis = axes[wall];
    return {wall, atEnd, atEnd ? axis.end : axis.start, atEnd ? axis.direction * -1.0 : axis.direction,
            axis.halfThickness, axis.length};
}

// The cap of a wall end, from the corner left of `outgoing` to the corner right of it: the
// order in which a counter-clockwise outline passes the end.
using Cap = std::vector<Vec2>;

Cap squareCap(const WallEnd& end) { return {end.leftLinePoint(), end.rightLinePoint()}; }

// Cuts a wall end at a line: the intersections of the wall's two side lines with it.
std::optional<Cap> capAtLine(const WallEnd& end, Vec2 linePoint, Vec2 lineDirection) {
    if (std::abs(cross(end.outgoing, lineDirection)) < kButtMinSine) {
        return std::nullopt;
    }
    auto left = detail::intersectLines(end.leftLinePoint(), end.outgoing, linePoint, lineDirection);
    auto right = detail::intersectLines(end.rightLinePoint(), end.outgoing, linePoint, lineDirection);
    if (!left || !right) {
        return std::nullopt;
    }
    return Cap{*left, *right};
}

// The face line of `wall` on the side that `towards` points to.
std::pair<Vec2, Vec2> faceLine(const WallEnd& wall, Vec2 towards) {
    const Vec2 normal = wall.leftNormal();
    const double side = dot(normal, towards) >= 0.0 ? 1.0 : -1.0;
    return {wall.point + normal * (side * wall.halfThickness), wall.outgoing};
}

// How the gap between wall `a`'s left face and the next wall `b`'s right face (counter-clockwise
// around the join point) is closed.
struct GapCorner {
    enum class Kind { Shared, Bevel, Separate } kind = Kind::Separate;
    Vec2 shared;  // Shared: the corner both walls use
};

GapCorner gapCorner(const WallEnd& a, const WallEnd& b) {
    const Vec2 node = a.point;
    const double maxThickness = 2.0 * std::max(a.halfThickness, b.halfThickness);
    auto corner = detail::intersectLines(a.leftLinePoint(), a.outgoing, b.rightLinePoint(), b.outgoing);
    if (!corner) {
        if (dot(a.outgoing, b.outgoing) < 0.0) {
            // A straight continuation: the corner sits on the perpendicular through the point.
            return {GapCorner::Kind::Shared, node + a.leftNormal() * (0.5 * (a.halfThickness + b.halfThickness))};
        }
        return {GapCorner::Kind::Separate, {}};  // walls on top of each other: the Boolean pass decides
    }
    // Gap angle counter-clockwise from a to b: below 180° the corner lies between the walls
    // (the inner corner), above 180° it lies behind the join point (the outer corner).
    const bool innerCorner = cross(a.outgoing, b.outgoing) > 0.0 ||
                             (cross(a.outgoing, b.outgoing) == 0.0 && dot(a.outgoing, b.outgoing) > 0.0);
    if (innerCorner) {
        const double alongA = dot(*corner - node, a.outgoing);
        const double alongB = dot(*corner - node, b.outgoing);
        if (alongA > 0.5 * a.length || alongB > 0.5 * b.length) {
            return {GapCorner::Kind::Separate, {}};  // the cut would run past the middle of a wall
        }
        return {GapCorner::Kind::Shared, *corner};
    }
    if (distance(*corner, node) > kMiterLimit * maxThickness) {
        return {GapCorner::Kind::Bevel, {}};
    }
    return {GapCorner::Kind::Shared, *corner};
}

// Caps for walls mitered around a join point, ordered counter-clockwise by direction.
void miterAround(const std::vector<WallEnd>& ends, std::vector<Cap*>& caps) {
    const std::size_t count = ends.size();
    std::vector<GapCorner> gaps(count);
    for (std::size_t i = 0; i < count; ++i) {
        gaps[i] = gapCorner(ends[i], ends[(i + 1) % count]);
    }
    for (std::size_t i = 0; i < count; ++i) {
        const WallEnd& end = ends[i];
        const GapCorner& left = gaps[i];                      // between this wall and the next
        const GapCorner& right = gaps[(i + count - 1) % count];  // between the previous wall and this one
        Cap cap;
        switch (left.kind) {
            case GapCorner::Kind::Shared: cap.push_back(left.shared); break;
            case GapCorner::Kind::Bevel:
                // This wall takes the bevel triangle: its own corner, then the next wall's.
                cap.push_back(end.leftLinePoint());
                cap.push_back(ends[(i + 1) % count].rightLinePoint());
                break;
            case GapCorner::Kind::Separate: cap.push_back(end.leftLinePoint()); break;
        }
        cap.push_back(end.point);
        cap.push_back(right.kind == GapCorner::Kind::Shared ? right.shared : end.rightLinePoint());
        *caps[i] = std::move(cap);
    }
}

// Two walls at a point, one running through: the runner reaches the other's outer face, the
// other stops at the runner's inner face.
bool throughJoin(const WallEnd& runner, const WallEnd& stopper, Cap& runnerCap, Cap& stopperCap) {
    const auto [outerPoint, outerDirection] = faceLine(stopper, runner.outgoing * -1.0);
    const auto [innerPoint, innerDirection] = faceLine(runner, stopper.outgoing);
    auto runnerCut = capAtLine(runner, outerPoint, outerDirection);
    auto stopperCut = capAtLine(stopper, innerPoint, innerDirection);
    if (!runnerCut || !stopperCut) {
        return false;
    }
    const double limit = kMiterLimit * 2.0 * std::max(runner.halfThickness, stopper.halfThickness);
    for (const Vec2& point : {(*runnerCut)[0], (*runnerCut)[1], (*stopperCut)[0], (*stopperCut)[1]}) {
        if (distance(point, runner.point) > limit) {
            return false;
        }
    }
    runnerCap = *runnerCut;
    stopperCap = *stopperCut;
    return true;
}

struct Assembled {
    Ring outline;
    bool valid = false;
};

Assembled assemble(const Cap& startCap, const Cap& endCap) {
    Ring ring = endCap;
    ring.insert(ring.end(), startCap.begin(), startCap.end());
    ring = detail::withoutDuplicatePoints(ring, 1e-9);
    ring = withoutCollinearPoints(ring, 1e-9);
    Assembled result;
    result.valid = ring.size() >= 3 && detail::allFinite(ring) && detail::signedArea(ring) > kPieceMinArea &&
                   detail::isSimplePolygon(ring);
    result.outline = std::move(ring);
    return result;
}

double segmentDistance(Vec2 p, Vec2 a, Vec2 b) {
    const Vec2 d = b - a;
    const double lengthSquared = dot(d, d);
    const double f = lengthSquared > 0.0 ? std::clamp(dot(p - a, d) / lengthSquared, 0.0, 1.0) : 0.0;
    return distance(p, a + d * f);
}

// A Boolean piece after rounding, made fit for extrusion.
struct CleanedPiece {
    std::vector<Ring> rings;     // simple, counter-clockwise, at least kPieceMinArea each
    std::vector<Ring> cavities;  // loops the ring enclosed by touching itself from inside (counter-clockwise)
    std::size_t slivers = 0;     // loops below kPieceMinArea, left out
    std::size_t broken = 0;      // loops that stayed self-intersecting, left out
};

// Merges points closer than kMergeDistance, drops collinear points and hair-thin spikes, and
// splits the ring wherever a point comes within kMergeDistance of another part of the ring
// (self-touching rings, as rounding leaves them): every loop ends up simple or is reported.
CleanedPiece cleanPiece(const Ring& raw) {
    CleanedPiece result;
    std::vector<Ring> pending{raw};
    while (!pending.empty()) {
        Ring ring = detail::withoutDuplicatePoints(pending.back(), kMergeDistance);
        pending.pop_back();
        ring = withoutCollinearPoints(ring, kMergeDistance);
        const std::size_t n = ring.size();
        bool split = false;
        for (std::size_t i = 0; i < n && n >= 3 && !split; ++i) {
            for (std::size_t e = 0; e < n && !split; ++e) {
                const std::size_t f = (e + 1) % n;
                if (e == i || f == i || segmentDistance(ring[i], ring[e], ring[f]) > kMergeDistance) {
                    continue;
                }
                // Point i touches edge e–f: one loop runs i … e, the other f … back to i.
                Ring first;
                for (std::size_t k = i;; k = (k + 1) % n) {
                    first.push_back(ring[k]);
                    if (k == e) {
                        break;
                    }
                }
                Ring second{ring[i]};
                for (std::size_t k = f; k != i; k = (k + 1) % n) {
                    second.push_back(ring[k]);
                }
                pending.push_back(std::move(first));
                pending.push_back(std::move(second));
                split = true;
            }
        }
        if (split) {
            continue;
        }
        const double area = n >= 3 ? detail::signedArea(ring) : 0.0;
        if (std::abs(area) < kPieceMinArea) {
            ++result.slivers;
        } else if (!detail::isSimplePolygon(ring)) {
            ++result.broken;
        } else if (area > 0.0) {
            result.rings.push_back(std::move(ring));
        } else {
            std::reverse(ring.begin(), ring.end());
            result.cavities.push_back(std::move(ring));
        }
    }
    std::reverse(result.rings.begin(), result.rings.end());  // loops split off first come first
    return result;
}

// Pieces of one wall that touch got their common corners from different exact points, so the
// corners can differ by a rounding error; one solid's faces would then meet at two points 1e-15
// apart. Such corners take the earlier piece's value, unless that breaks the later piece.
std::vector<Ring> withSharedCorners(std::vector<Ring> pieces) {
    for (std::size_t later = 1; later < pieces.size(); ++later) {
        Ring snapped = pieces[later];
        bool moved = false;
        for (Vec2& point : snapped) {
            for (std::size_t earlier = 0; earlier < later; ++earlier) {
                for (const Vec2& corner : pieces[earlier]) {
                    if (point != corner && distance(point, corner) <= kMergeDistance) {
                        point = corner;
                        moved = true;
                    }
                }
            }
        }
        if (moved && detail::isSimplePolygon(snapped) && detail::signedArea(snapped) >= kPieceMinArea) {
            pieces[later] = std::move(snapped);
        }
    }
    return pieces;
}

struct Box {
    double minX = INFINITY, minY = INFINITY, maxX = -INFINITY, maxY = -INFINITY;
    explicit Box(const Ring& ring) {
        for (const Vec2& p : ring) {
            minX = std::min(minX, p.x);
            minY = std::min(minY, p.y);
            maxX = std::max(maxX, p.x);
            maxY = std::max(maxY, p.y);
        }
    }
    bool overlaps(const Box& other) const {
        return minX < other.maxX && other.minX < maxX && minY < other.maxY && other.minY < maxY;
    }
};

}  // namespace

FootprintRemainder subtractFromFootprint(const std::vector<Vec2>& outline, const std::vector<std::vector<Vec2>>& clips,
                                         Vec2 axisDirection) {
    // Exact subtraction, then cleaning. A cavity (a ring touching itself around an area it
    // does not own) is subtracted again; only rounding makes those.
    FootprintRemainder result;
    std::vector<Ring> raw = clips.empty() ? std::vector<Ring>{outline}
                                          : detail::subtractIntoPieces(outline, clips, axisDirection);
    for (int pass = 0; pass < 2 && !raw.empty(); ++pass) {
        std::vector<Ring> rings;
        std::vector<Ring> cavities;
        for (const Ring& ring : raw) {
            CleanedPiece cleaned = cleanPiece(ring);
            rings.insert(rings.end(), cleaned.rings.begin(), cleaned.rings.end());
            cavities.insert(cavities.end(), cleaned.cavities.begin(), cleaned.cavities.end());
            result.slivers += cleaned.slivers;
            result.broken += cleaned.broken;
        }
        raw.clear();
        if (cavities.empty() || pass == 1) {
            result.pieces = std::move(rings);
            result.broken += cavities.size();
            break;
        }
        for (const Ring& ring : rings) {
            for (Ring& piece : detail::subtractIntoPieces(ring, cavities, axisDirection)) {
                raw.push_back(std::move(piece));
            }
        }
    }
    result.pieces = withSharedCorners(std::move(result.pieces));
    return result;
}

namespace {

// The steps of computeWallFootprints, in the order it runs them. Each reports through one
// FootprintReport, so the diagnostics keep the order of the steps.
class FootprintReport {
public:
    FootprintReport(const std::vector<Wall>& walls, const std::string& floorPointer, std::vector<Diagnostic>& diagnostics)
        : m_walls(walls), m_floorPointer(floorPointer), m_diagnostics(diagnostics) {}

    void operator()(Severity severity, const char* code, std::size_t wall, std::string message, std::string hint) const {
        m_diagnostics.push_back({severity, code, m_walls[wall].id, m_floorPointer + "/walls/" + std::to_string(wall), 0, 0,
                                 std::move(message), std::move(hint)});
    }

private:
    const std::vector<Wall>& m_walls;
    const std::string& m_floorPointer;
    std::vector<Diagnostic>& m_diagnostics;
};

// Endpoints within kJoinTolerance of each other, as sets: parent links towards the earliest
// endpoint of the set, which names the join point. Endpoint ids are wall * 2 + atEnd.
struct JoinPoints {
    std::vector<std::size_t> endIds;  // the usable walls' endpoints, in wall order
    std::vector<std::size_t> parent;

    std::size_t root(std::size_t id) {
        while (parent[id] != id) {
            id = parent[id] = parent[parent[id]];
        }
        return id;
    }
};

// Step 1a: walls with finite points, a positive thickness and at least 1 mm of length.
std::vector<WallAxis> wallAxes(const std::vector<Wall>& walls, const FootprintReport& report) {
    std::vector<WallAxis> axes(walls.size());
    for (std::size_t i = 0; i < walls.size(); ++i) {
        const Wall& wall = walls[i];
        if (!isFinite(wall.start) || !isFinite(wall.end) || !std::isfinite(wall.thickness) || wall.thickness <= 0.0) {
            report(Severity::Error, "wall-bad-geometry", i, "wall '" + wall.id + "' has a non-finite point or a thickness that is not positive",
                   "give both points finite coordinates and the thickness a positive value");
            continue;
        }
        if (distance(wall.start, wall.end) < kJoinTolerance) {
            report(Severity::Warning, "wall-zero-length", i, "wall '" + wall.id + "' is shorter than 1 mm and is left out of the 3D model",
                   "delete the wall or move one of its points");
            continue;
        }
        axes[i] = {true, wall.start, wall.end, {}, 0.5 * wall.thickness, 0.0};
    }
    return axes;
}

// Step 1b: endpoints closer than 1 mm become one join point (small drawing gaps close).
JoinPoints joinPoints(const std::vector<WallAxis>& axes) {
    JoinPoints joins;
    for (std::size_t i = 0; i < axes.size(); ++i) {
        if (axes[i].usable) {
            joins.endIds.push_back(i * 2);
            joins.endIds.push_back(i * 2 + 1);
        }
    }
    auto endPoint = [&](std::size_t id) { return id % 2 ? axes[id / 2].end : axes[id / 2].start; };
    joins.parent.resize(axes.size() * 2);
    std::iota(joins.parent.begin(), joins.parent.end(), std::size_t{0});
    const std::vector<std::size_t>& endIds = joins.endIds;
    for (std::size_t a = 0; a < endIds.size(); ++a) {
        for (std::size_t b = a + 1; b < endIds.size(); ++b) {
            if (endIds[a] / 2 != endIds[b] / 2 && distance(endPoint(endIds[a]), endPoint(endIds[b])) <= kJoinTolerance) {
                const std::size_t ra = joins.root(endIds[a]);
                const std::size_t rb = joins.root(endIds[b]);
                joins.parent[std::max(ra, rb)] = std::min(ra, rb);  // the earliest endpoint names the join point
            }
        }
    }
    return joins;
}

// Step 1c: every axis runs between its join points; one that collapses to a point goes.
void snapToJoinPoints(std::vector<WallAxis>& axes, JoinPoints& joins, const std::vector<Wall>& walls,
                      const FootprintReport& report) {
    std::vector<Vec2> snapped(axes.size() * 2);
    for (std::size_t id : joins.endIds) {
        const std::size_t r = joins.root(id);
        snapped[id] = r % 2 ? axes[r / 2].end : axes[r / 2].start;
    }
    for (std::size_t i = 0; i < axes.size(); ++i) {
        if (!axes[i].usable) {
            continue;
        }
        axes[i].start = snapped[i * 2];
        axes[i].end = snapped[i * 2 + 1];
        axes[i].length = distance(axes[i].start, axes[i].end);
        if (axes[i].length < kJoinTolerance) {
            report(Severity::Warning, "wall-zero-length", i, "wall '" + walls[i].id + "' collapses to a point when its ends are joined to nearby walls",
                   "delete the wall or move one of its points");
            axes[i].usable = false;
            continue;
        }
        axes[i].direction = (axes[i].end - axes[i].start) * (1.0 / axes[i].length);
    }
}

// The wall ends meeting at each join point, in the order the join points are first met.
std::vector<std::vector<WallEnd>> joinGroups(const std::vector<WallAxis>& axes, JoinPoints& joins) {
    std::vector<std::vector<WallEnd>> groups;
    std::vector<std::size_t> groupOfRoot(axes.size() * 2, SIZE_MAX);
    for (std::size_t id : joins.endIds) {
        if (!axes[id / 2].usable) {
            continue;
        }
        const std::size_t r = joins.root(id);
        if (groupOfRoot[r] == SIZE_MAX) {
            groupOfRoot[r] = groups.size();
            groups.emplace_back();
        }
        groups[groupOfRoot[r]].push_back(wallEnd(axes, id / 2, id % 2 == 1));
    }
    return groups;
}

// The cap at each end of each wall.
struct WallCaps {
    std::vector<Cap> start;
    std::vector<Cap> end;
    Cap& of(const WallEnd& wallEnd) { return wallEnd.atEnd ? end[wallEnd.wall] : start[wallEnd.wall]; }
};

// A free end: a T-junction when it lies in (or within 1 mm of) another wall, whose near face it
// then stops at; otherwise it stays square.
void capFreeEnd(const WallEnd& end, const std::vector<WallAxis>& axes, WallCaps& caps) {
    std::optional<std::size_t> host;
    double hostDistance = INFINITY;
    for (std::size_t other = 0; other < axes.size(); ++other) {
        const WallAxis& axis = axes[other];
        if (other == end.wall || !axis.usable) {
            continue;
        }
        const Vec2 relative = end.point - axis.start;
        const double along = dot(relative, axis.direction);
        const double across = std::abs(cross(axis.direction, relative));
        if (along >= -kJoinTolerance && along <= axis.length + kJoinTolerance && across <= axis.halfThickness + kJoinTolerance &&
            across < hostDistance && std::abs(cross(axis.direction, end.outgoing)) >= kButtMinSine) {
            host = other;
            hostDistance = across;
        }
    }
    if (host) {
        // Stop at the host's face on the side the wall's body comes from.
        const auto [facePoint, faceDirection] = faceLine(wallEnd(axes, *host, false), end.outgoing);
        if (auto cap = capAtLine(end, facePoint, faceDirection)) {
            caps.of(end) = *cap;
        }
    }
}

// Two walls at a point: one runs through when the join preferences say so and the angle allows,
// otherwise they are mitered.
void capPair(const std::vector<WallEnd>& group, const std::vector<Wall>& walls, WallCaps& caps, const FootprintReport& report) {
    const Wall& wallA = walls[group[0].wall];
    const Wall& wallB = walls[group[1].wall];
    const WallJoin joinA = group[0].atEnd ? wallA.joinAtEnd : wallA.joinAtStart;
    const WallJoin joinB = group[1].atEnd ? wallB.joinAtEnd : wallB.joinAtStart;
    std::optional<std::size_t> runner;
    if ((joinA == WallJoin::Through && joinB != WallJoin::Through) || (joinB == WallJoin::Butt && joinA != WallJoin::Butt)) {
        runner = 0;
    } else if ((joinB == WallJoin::Through && joinA != WallJoin::Through) ||
               (joinA == WallJoin::Butt && joinB != WallJoin::Butt)) {
        runner = 1;
    }
    if (runner) {
        const WallEnd& run = group[*runner];
        const WallEnd& stop = group[1 - *runner];
        if (throughJoin(run, stop, caps.of(run), caps.of(stop))) {
            return;
        }
        report(Severity::Info, "wall-join-mitered", run.wall,
               "walls '" + walls[run.wall].id + "' and '" + walls[stop.wall].id +
                   "' meet too flat for one to run through; they are mitered instead",
               "");
    }
    std::vector<Cap*> pair{&caps.of(group[0]), &caps.of(group[1])};
    miterAround(group, pair);
}

// Three or more walls at a point: a straight pair (opposite within 1°, equal thickness) runs
// through and the others stop at its faces; without one, every neighbouring pair is mitered.
void capCrossing(const std::vector<WallEnd>& group, WallCaps& caps) {
    std::optional<std::pair<std::size_t, std::size_t>> straight;
    double best = kStraightCosine;
    for (std::size_t i = 0; i < group.size(); ++i) {
        for (std::size_t j = i + 1; j < group.size(); ++j) {
            const double opposite = -dot(group[i].outgoing, group[j].outgoing);
            if (opposite > best && std::abs(group[i].halfThickness - group[j].halfThickness) < 1e-9) {
                best = opposite;
                straight = {i, j};
            }
        }
    }
    if (!straight) {
        std::vector<Cap*> all;
        for (const WallEnd& end : group) {
            all.push_back(&caps.of(end));
        }
        miterAround(group, all);
        return;
    }
    const WallEnd& first = group[straight->first];
    const WallEnd& second = group[straight->second];
    const GapCorner firstLeft = gapCorner(first, second);
    const GapCorner secondLeft = gapCorner(second, first);
    caps.of(first) = {firstLeft.kind == GapCorner::Kind::Shared ? firstLeft.shared : first.leftLinePoint(),
                      secondLeft.kind == GapCorner::Kind::Shared ? secondLeft.shared : first.rightLinePoint()};
    caps.of(second) = {secondLeft.kind == GapCorner::Kind::Shared ? secondLeft.shared : second.leftLinePoint(),
                       firstLeft.kind == GapCorner::Kind::Shared ? firstLeft.shared : second.rightLinePoint()};
    for (std::size_t i = 0; i < group.size(); ++i) {
        if (i == straight->first || i == straight->second) {
            continue;
        }
        const auto [facePoint, faceDirection] = faceLine(first, group[i].outgoing);
        if (auto cap = capAtLine(group[i], facePoint, faceDirection)) {
            caps.of(group[i]) = *cap;
        }
    }
}

// Step 2: caps, square by default, adjusted at join points and T-junctions.
WallCaps wallCaps(const std::vector<std::vector<WallEnd>>& groups, const std::vector<WallAxis>& axes,
                  const std::vector<Wall>& walls, const FootprintReport& report) {
    WallCaps caps{std::vector<Cap>(walls.size()), std::vector<Cap>(walls.size())};
    for (const auto& group : groups) {
        for (const WallEnd& end : group) {
            caps.of(end) = squareCap(end);
        }
    }
    for (std::vector<WallEnd> group : groups) {
        if (group.size() == 1) {
            capFreeEnd(group.front(), axes, caps);
            continue;
        }
        // Counter-clockwise by direction, as the miters go around the point.
        std::sort(group.begin(), group.end(), [](const WallEnd& a, const WallEnd& b) {
            const double angleA = std::atan2(a.outgoing.y, a.outgoing.x);
            const double angleB = std::atan2(b.outgoing.y, b.outgoing.x);
            return angleA != angleB ? angleA < angleB : a.id() < b.id();
        });
        if (group.size() == 2) {
            capPair(group, walls, caps, report);
        } else {
            capCrossing(group, caps);
        }
    }
    return caps;
}

// Step 3: outlines; a join that gives a broken outline falls back to the plain quad.
std::vector<Ring> wallOutlines(const std::vector<WallAxis>& axes, const WallCaps& caps, const std::vector<Wall>& walls,
                               const FootprintReport& report) {
    std::vector<Ring> outlines(walls.size());
    for (std::size_t i = 0; i < walls.size(); ++i) {
        if (!axes[i].usable) {
            continue;
        }
        Assembled joined = assemble(caps.start[i], caps.end[i]);
        if (!joined.valid) {
            report(Severity::Warning, "wall-join-failed", i,
                   "the joins of wall '" + walls[i].id + "' give no simple outline; it is drawn square-ended and trimmed against earlier walls",
                   "check the walls meeting at its ends for very short walls or sharp angles");
            joined = assemble(squareCap(wallEnd(axes, i, false)), squareCap(wallEnd(axes, i, true)));
        }
        outlines[i] = std::move(joined.outline);
    }
    return outlines;
}

// Step 4: residual overlaps (X crossings, collinear overlaps, acute corners of short walls):
// each wall loses what the earlier walls' final footprints cover, in wall order.
std::vector<std::vector<Ring>> withoutOverlaps(const std::vector<Ring>& outlines, const std::vector<WallAxis>& axes,
                                               const std::vector<Wall>& walls, const FootprintReport& report) {
    std::vector<std::vector<Ring>> pieces(walls.size());
    std::vector<Box> boxes;
    std::vector<Ring> placed;
    for (std::size_t i = 0; i < walls.size(); ++i) {
        if (!axes[i].usable) {
            continue;
        }
        if (outlines[i].size() < 3) {
            report(Severity::Warning, "wall-no-area", i, "wall '" + walls[i].id + "' is too thin to have a footprint and is left out of the 3D model",
                   "give the wall a thickness of at least a few millimetres");
            continue;
        }
        const Box box(outlines[i]);
        std::vector<Ring> clips;
        for (std::size_t k = 0; k < placed.size(); ++k) {
            if (boxes[k].overlaps(box) && detail::interiorsOverlap(outlines[i], placed[k])) {
                clips.push_back(placed[k]);
            }
        }
        FootprintRemainder remainder = subtractFromFootprint(outlines[i], clips, axes[i].direction);
        std::vector<Ring> wallPieces = std::move(remainder.pieces);
        if (remainder.broken > 0) {
            report(Severity::Warning, "wall-piece-invalid", i,
                   "part of the footprint of wall '" + walls[i].id + "' could not be made a simple polygon and is left out of the 3D model",
                   "check the walls overlapping it for points a fraction of a millimetre apart");
        }
        if (wallPieces.empty()) {
            report(Severity::Warning, "wall-covered", i,
                   "wall '" + walls[i].id + "' lies entirely inside earlier walls and is left out of the 3D model",
                   "delete the duplicate wall");
            continue;
        }
        if (remainder.slivers > 0) {
            report(Severity::Info, "wall-sliver-dropped", i,
                   "slivers of wall '" + walls[i].id + "' left after subtracting earlier walls (under 0.01 mm²) are left out",
                   "");
        }
        for (const Ring& ring : wallPieces) {
            placed.push_back(ring);
            boxes.emplace_back(ring);
        }
        pieces[i] = std::move(wallPieces);
    }
    return pieces;
}

// Step 5: the footprints, each piece with its wall's height (the floor's when it has none or a
// bad one).
std::vector<WallFootprint> footprintsWithHeights(const Floor& floor, std::vector<std::vector<Ring>> pieces,
                                                 const FootprintReport& report) {
    std::vector<WallFootprint> footprints;
    const std::vector<Wall>& walls = floor.walls;
    const double topDefault = floor.height;
    for (std::size_t i = 0; i < walls.size(); ++i) {
        if (pieces[i].empty()) {
            continue;
        }
        double top = walls[i].height.value_or(topDefault);
        if (!std::isfinite(top) || top <= 0.0) {
            report(Severity::Warning, "wall-bad-height", i,
                   "wall '" + walls[i].id + "' has a height that is not positive; the floor's height is used",
                   "give the wall a positive height or none");
            top = topDefault;
        }
        for (Ring& ring : pieces[i]) {
            footprints.push_back({walls[i].id, i, std::move(ring), 0.0, top});
        }
    }
    return footprints;
}

}  // namespace

FloorFootprints computeWallFootprints(const Floor& floor, const std::string& floorPointer) {
    FloorFootprints result;
    result.floorId = floor.id;
    const std::vector<Wall>& walls = floor.walls;
    const FootprintReport report(walls, floorPointer, result.diagnostics);
    // Join points first: every later step looks at the walls meeting there.
    std::vector<WallAxis> axes = wallAxes(walls, report);
    JoinPoints joins = joinPoints(axes);
    snapToJoinPoints(axes, joins, walls, report);
    const std::vector<std::vector<WallEnd>> groups = joinGroups(axes, joins);
    // The joins shape the ends; only what they leave overlapping goes to the exact Booleans.
    const WallCaps caps = wallCaps(groups, axes, walls, report);
    const std::vector<Ring> outlines = wallOutlines(axes, caps, walls, report);
    result.walls = footprintsWithHeights(floor, withoutOverlaps(outlines, axes, walls, report), report);
    return result;
}

}  // namespace libfloor
