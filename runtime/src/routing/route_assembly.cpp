// SPDX-License-Identifier: Apache-2.0
#include "route_assembly.hpp"

#include "funnel.hpp"
#include "line_walk.hpp"
#include "mesh_points.hpp"

#include <libfloor_rt/portable_math.hpp>

#include <algorithm>
#include <cmath>

namespace libfloor::rt::detail {
namespace {

struct RawPoint {
    double x, y, z;
    std::uint32_t triangle;  // the stretch from this point on lies in it
    bool ride = false;       // an elevator ride starts here
    std::uint32_t rideElement = 0;
};

double distance3(const RawPoint& a, const RawPoint& b) {
    return std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) + (a.z - b.z) * (a.z - b.z));
}

// Height along the original edge right -> left at a 2D point on it.
struct Vertex3 {
    double x, y, z;
};
Vertex3 vertex3(const NavVertex& v) { return {v.x, v.y, v.z}; }

double heightOnEdge(const NavVertex& rightVertex, const NavVertex& leftVertex, Point2 p) {
    const Vertex3 right = vertex3(rightVertex), left = vertex3(leftVertex);
    const double width = portable::hypot(left.x - right.x, left.y - right.y);
    const double s = width > 0.0 ? std::clamp(portable::hypot(p.x - right.x, p.y - right.y) / width, 0.0, 1.0) : 0.0;
    return right.z + s * (left.z - right.z);
}

MeshPoint centroidOf(const Router& router, std::uint32_t triangle) { return centroid(router.map().mesh, triangle); }

struct Stretch {
    std::vector<Portal> portals;
    std::vector<PortalEnds> ends;
};

Stretch portalsOf(const Router& router, const std::vector<std::uint32_t>& run) {
    const NavMeshView& mesh = router.map().mesh;
    Stretch stretch;
    for (std::size_t i = 0; i + 1 < run.size(); ++i) {
        const PortalEnds e = portalBetween(mesh, run[i], run[i + 1]);
        const NavVertex &l = mesh.vertices[e.left], &r = mesh.vertices[e.right];
        stretch.portals.push_back(shrinkPortal({{l.x, l.y}, {r.x, r.y}}, router.isBoundaryVertex(e.left),
                                               router.isBoundaryVertex(e.right), router.settings().clearance));
        stretch.ends.push_back(e);
    }
    return stretch;
}

// A shortest path bends only at corners of obstacles. The A* channel can pass an inner vertex of
// the mesh on the wrong side, so that the pulled string bends there: replace the channel around
// such a bend by the triangles the straight line crosses, and pull again.
bool straightenOnce(const Router& router, const std::vector<bool>& allowed, std::vector<std::uint32_t>& run, const Stretch& stretch,
                    const std::vector<FunnelCorner>& corners, std::vector<std::uint32_t>& keep) {
    const std::size_t last = run.size() - 1;
    for (std::size_t k = 1; k + 1 < corners.size(); ++k) {
        const FunnelCorner& corner = corners[k];
        if (corner.portal == 0 || corner.portal > stretch.ends.size()) continue;
        const PortalEnds& e = stretch.ends[corner.portal - 1];
        const std::uint32_t vertex = corner.onLeft ? e.left : e.right;
        if (router.isBoundaryVertex(vertex) || std::find(keep.begin(), keep.end(), vertex) != keep.end()) continue;
        keep.push_back(vertex);  // tried once, whatever the outcome
        const std::size_t from = std::min(corners[k - 1].portal, last);
        const std::size_t toPortal = corners[k + 1].portal;
        const double targetZ = toPortal > stretch.ends.size()
                                   ? centroidOf(router, run[last]).z
                                   : heightOnEdge(router.map().mesh.vertices[stretch.ends[toPortal - 1].right],
                                                  router.map().mesh.vertices[stretch.ends[toPortal - 1].left], corners[k + 1].point);
        const std::vector<std::uint32_t> line =
            walkLine(router, allowed, corners[k - 1].point, run[from], {corners[k + 1].point, targetZ, 1.0});
        if (line.empty()) continue;
        const auto found = std::find(run.begin() + static_cast<std::ptrdiff_t>(from), run.end(), line.back());
        if (found == run.end()) continue;
        std::vector<std::uint32_t> spliced(run.begin(), run.begin() + static_cast<std::ptrdiff_t>(from));
        spliced.insert(spliced.end(), line.begin(), line.end());
        spliced.insert(spliced.end(), found + 1, run.end());
        std::vector<std::uint32_t> sorted = spliced;
        std::sort(sorted.begin(), sorted.end());
        if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) continue;
        run = std::move(spliced);
        return true;
    }
    return false;
}

// Appends one stretch between rides: triangles run[0..] from `from` to `to`.
void pullStretch(const Router& router, const std::vector<bool>& allowed, std::vector<std::uint32_t> run, const NavLocation& from,
                 const NavLocation& to, std::vector<RawPoint>& out) {
    const NavMeshView& mesh = router.map().mesh;
    const Point2 a{from.position.x, from.position.y}, b{to.position.x, to.position.y};
    Stretch stretch = portalsOf(router, run);
    std::vector<FunnelCorner> corners = pullString(a, b, stretch.portals);
    std::vector<std::uint32_t> keep;
    // Each round removes one bend or gives up on it, so the rounds are bounded.
    for (int round = 0; round < 16 && straightenOnce(router, allowed, run, stretch, corners, keep); ++round) {
        stretch = portalsOf(router, run);
        corners = pullString(a, b, stretch.portals);
    }
    const std::vector<Portal>& portals = stretch.portals;
    const std::vector<PortalEnds>& ends = stretch.ends;
    const std::size_t last = run.size() - 1;
    auto pointAtPortal = [&](std::size_t index, Point2 p) {
        // index: 0 start, 1..n portals, n + 1 end (n = run.size() - 1)
        if (index == 0) return RawPoint{from.position.x, from.position.y, from.position.z, run[0]};
        if (index > portals.size()) return RawPoint{to.position.x, to.position.y, to.position.z, run[last]};
        const PortalEnds& e = ends[index - 1];
        return RawPoint{p.x, p.y, heightOnEdge(mesh.vertices[e.right], mesh.vertices[e.left], p), run[index]};
    };
    for (std::size_t k = 0; k < corners.size(); ++k) {
        out.push_back(pointAtPortal(corners[k].portal, corners[k].point));
        if (k + 1 == corners.size()) break;
        const Point2 p = corners[k].point, q = corners[k + 1].point;
        // Crossings with the portals passed between two corners.
        for (std::size_t j = corners[k].portal + 1; j < corners[k + 1].portal && j <= portals.size(); ++j) {
            const PortalEnds& e = ends[j - 1];
            const Vertex3 l = vertex3(mesh.vertices[e.left]), r = vertex3(mesh.vertices[e.right]);
            const double ex = l.x - r.x, ey = l.y - r.y, dx = q.x - p.x, dy = q.y - p.y;
            const double denominator = ex * dy - ey * dx;
            double s = 0.5;
            if (std::abs(denominator) > 1e-15) s = std::clamp(((p.x - r.x) * dy - (p.y - r.y) * dx) / denominator, 0.0, 1.0);
            const Point2 c{r.x + s * ex, r.y + s * ey};
            out.push_back(RawPoint{c.x, c.y, r.z + s * (l.z - r.z), run[j]});
        }
    }
}

}  // namespace

RouteMove moveOf(NavSurfaceClass surface) {
    switch (surface) {
    case NavSurfaceClass::Door: return RouteMove::Door;
    case NavSurfaceClass::Stair:
    case NavSurfaceClass::Landing: return RouteMove::Stairs;
    case NavSurfaceClass::Escalator: return RouteMove::Escalator;
    case NavSurfaceClass::Ramp: return RouteMove::Ramp;
    default: return RouteMove::Walk;
    }
}

RouteResult assembleRoute(const Router& router, const std::vector<bool>& allowed, const std::vector<ChannelStep>& channel,
                          const NavLocation& start, const NavLocation& goal, RouteProfile profile) {
    const NavMeshView& mesh = router.map().mesh;
    std::vector<RawPoint> raw;
    double rideTime = 0.0;
    std::size_t begin = 0;
    NavLocation from = start;
    while (begin < channel.size()) {
        std::size_t end = begin + 1;
        while (end < channel.size() && !channel[end].byElevator) ++end;
        std::vector<std::uint32_t> run;
        for (std::size_t i = begin; i < end; ++i) run.push_back(channel[i].triangle);
        const bool ride = end < channel.size();
        const NavLocation to = ride ? router.stopAnchor(channel[end].fromStop) : goal;
        pullStretch(router, allowed, run, from, to, raw);
        if (ride) {
            raw.back().ride = true;
            raw.back().rideElement = mesh.elevatorStops[channel[end].fromStop].element;
            rideTime += router.elevatorTime(channel[end].fromStop, channel[end].toStop);
            from = router.stopAnchor(channel[end].toStop);
        }
        begin = end;
    }

    RouteResult result;
    result.status = RouteStatus::Ok;
    result.time = rideTime;
    for (std::size_t i = 0; i + 1 < raw.size(); ++i) {
        if (raw[i].ride) continue;
        const double d = distance3(raw[i], raw[i + 1]);
        result.length += d;
        result.time += router.travelTime(raw[i].triangle, d, profile);
    }

    auto toPoint = [&](const RawPoint& p) {
        const NavTriangle& t = mesh.triangles[p.triangle];
        RoutePoint point;
        point.x = p.x;
        point.y = p.y;
        point.z = p.z;
        point.floor = t.floor;
        point.triangle = p.triangle;
        point.move = p.ride ? RouteMove::Elevator : moveOf(static_cast<NavSurfaceClass>(t.surfaceClass));
        point.element = p.ride ? p.rideElement : t.element;
        return point;
    };
    // Keep the corners, the points where the way of moving changes and where the slope bends;
    // drop crossings in the middle of straight stretches of one kind.
    for (std::size_t i = 0; i < raw.size(); ++i) {
        RoutePoint point = toPoint(raw[i]);
        if (!result.points.empty()) {
            RoutePoint& previous = result.points.back();
            const bool tiny = std::abs(previous.x - point.x) < 1e-6 && std::abs(previous.y - point.y) < 1e-6 &&
                              std::abs(previous.z - point.z) < 1e-6;
            if (tiny && previous.move != RouteMove::Elevator) {
                // Same place: keep the later stretch's kind.
                if (i + 1 < raw.size()) previous = point;
                continue;
            }
        }
        if (result.points.size() >= 2) {
            const RoutePoint& a = result.points[result.points.size() - 2];
            const RoutePoint& b = result.points.back();
            const bool sameKind = a.move == b.move && (a.move == RouteMove::Walk || a.element == b.element) &&
                                  a.move != RouteMove::Elevator;
            if (sameKind) {
                // Distance of b from the 3D line a -> point.
                const double ux = point.x - a.x, uy = point.y - a.y, uz = point.z - a.z;
                const double vx = b.x - a.x, vy = b.y - a.y, vz = b.z - a.z;
                const double len2 = ux * ux + uy * uy + uz * uz;
                const double s = len2 > 0.0 ? (ux * vx + uy * vy + uz * vz) / len2 : 0.0;
                const double ox = vx - s * ux, oy = vy - s * uy, oz = vz - s * uz;
                if (s > 0.0 && s < 1.0 && ox * ox + oy * oy + oz * oz < 1e-4) result.points.pop_back();
            }
        }
        result.points.push_back(point);
    }
    if (result.points.size() == 1) result.points.push_back(result.points.front());
    result.points.back().move = RouteMove::Walk;
    return result;
}

}  // namespace libfloor::rt::detail
