// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/routing/route_instructions.hpp>

#include <libfloor_rt/number_format.hpp>
#include <libfloor_rt/portable_math.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace libfloor::rt {
namespace {

bool onFoot(RouteMove move) { return move == RouteMove::Walk || move == RouteMove::Door; }

double segmentDistance(double px, double py, double ax, double ay, double bx, double by) {
    const double dx = bx - ax, dy = by - ay;
    const double len2 = dx * dx + dy * dy;
    const double s = len2 > 0.0 ? std::clamp(((px - ax) * dx + (py - ay) * dy) / len2, 0.0, 1.0) : 0.0;
    return portable::hypot(px - (ax + s * dx), py - (ay + s * dy));
}

// The nearest room (by its outline) or point of interest on the floor within reach.
const BundlePlace* landmarkNear(std::span<const BundlePlace> places, std::uint16_t floor, double x, double y, double reach) {
    const BundlePlace* best = nullptr;
    double bestDistance = reach;
    for (const BundlePlace& place : places) {
        if (place.floor != floor || place.name.empty()) continue;
        double d = portable::hypot(place.x - x, place.y - y);
        if (place.isRoom && place.outline.size() >= 3) {
            d = std::numeric_limits<double>::infinity();
            for (std::size_t i = 0, j = place.outline.size() - 1; i < place.outline.size(); j = i++)
                d = std::min(d, segmentDistance(x, y, place.outline[j].first, place.outline[j].second, place.outline[i].first,
                                                place.outline[i].second));
        }
        // Points of interest beat rooms at the same distance: they are what people look for.
        if (!place.isRoom) d -= 0.5;
        if (d < bestDistance) {
            bestDistance = d;
            best = &place;
        }
    }
    return best;
}

std::string metres(double d) { return formatNumber(std::max(1.0, std::round(d)), 0) + " m"; }

std::string turnWord(double angleDeg) {
    const double a = std::abs(angleDeg);
    const char* side = angleDeg > 0 ? "left" : "right";
    if (a > 135.0) return std::string("turn sharp ") + side;
    if (a < 50.0) return std::string("bear ") + side;
    return std::string("turn ") + side;
}

std::string verticalText(const Router& router, RouteMove move, std::uint32_t element, double rise, int toFloor) {
    const RoutingMap& map = router.map();
    const std::string id = element < map.elements.size() ? " '" + map.elements[element].id + "'" : std::string();
    const char* way = rise > 0 ? "up" : "down";
    std::string what;
    switch (move) {
    case RouteMove::Stairs: what = "take the stairs" + id; break;
    case RouteMove::Escalator: what = "take the escalator" + id; break;
    case RouteMove::Ramp: what = "take the ramp" + id; break;
    case RouteMove::Elevator: what = "take the elevator" + id; break;
    default: what = "go"; break;
    }
    return what + " " + way + " to " + router.floorLabel(toFloor);
}

}  // namespace

std::vector<RouteInstruction> describeRoute(const Router& router, const RouteResult& route, std::span<const BundlePlace> places,
                                            const std::string& destinationName, const InstructionOptions& options) {
    std::vector<RouteInstruction> out;
    if (!route.ok() || route.points.size() < 2) return out;
    const std::vector<RoutePoint>& p = route.points;
    const std::size_t last = p.size() - 1;
    double walked = 0.0;
    std::size_t walkStart = 0;
    auto flushWalk = [&](std::size_t at) {
        if (walked >= 0.5) {
            RouteInstruction walk;
            walk.kind = InstructionKind::Walk;
            walk.text = "walk " + metres(walked);
            walk.distance = walked;
            walk.point = walkStart;
            walk.floor = p[walkStart].floor;
            out.push_back(walk);
        }
        walked = 0.0;
        walkStart = at;
    };

    std::size_t i = 0;
    while (i < last) {
        if (!onFoot(p[i].move)) {
            // A vertical stretch: stairs, escalator, ramp (several points) or one elevator ride.
            const RouteMove move = p[i].move;
            const std::uint32_t element = p[i].element;
            std::size_t j = i;
            double along = 0.0;
            while (j < last && p[j].move == move && p[j].element == element) {
                along += portable::hypot(portable::hypot(p[j + 1].x - p[j].x, p[j + 1].y - p[j].y), p[j + 1].z - p[j].z);
                ++j;
            }
            const double rise = p[j].z - p[i].z;
            // Floor reached: that of the ground after the stretch (a stair's own triangles carry
            // their lower floor, the point after it is on the floor it leads to).
            const int toFloor = p[j].floor;
            if (std::abs(rise) < 0.3 && move == RouteMove::Ramp) {
                // A ramp within one floor: just part of the walk.
                for (std::size_t k = i; k < j; ++k) walked += portable::hypot(p[k + 1].x - p[k].x, p[k + 1].y - p[k].y);
                i = j;
                continue;
            }
            flushWalk(i);
            RouteInstruction v;
            v.kind = InstructionKind::Vertical;
            v.text = verticalText(router, move, element, rise, toFloor);
            v.distance = move == RouteMove::Elevator ? 0.0 : along;
            v.point = i;
            v.floor = p[i].floor;
            out.push_back(v);
            i = j;
            walkStart = j;
            continue;
        }
        // On foot: accumulate straight stretches; a bend (or several close together around one
        // corner) is a turn.
        walked += portable::hypot(p[i + 1].x - p[i].x, p[i + 1].y - p[i].y);
        std::size_t k = i + 1;
        if (k >= last || !onFoot(p[k].move)) {
            i = k;
            continue;
        }
        const double inHeading = portable::atan2(p[i + 1].y - p[i].y, p[i + 1].x - p[i].x);
        double turned = 0.0, heading = inHeading;
        std::size_t end = k;
        // Merge the bends of one corner: while the next stretch is short, keep adding.
        while (end < last && onFoot(p[end].move)) {
            const double next = portable::atan2(p[end + 1].y - p[end].y, p[end + 1].x - p[end].x);
            double delta = next - heading;
            while (delta > std::numbers::pi) delta -= 2 * std::numbers::pi;
            while (delta < -std::numbers::pi) delta += 2 * std::numbers::pi;
            turned += delta;
            heading = next;
            const double length = portable::hypot(p[end + 1].x - p[end].x, p[end + 1].y - p[end].y);
            if (length >= options.mergeDistance || end + 1 >= last) break;
            walked += length;
            ++end;
        }
        const double turnedDeg = turned * 180.0 / std::numbers::pi;
        if (std::abs(turnedDeg) >= options.turnAngleDeg) {
            flushWalk(end);
            RouteInstruction turn;
            turn.kind = InstructionKind::Turn;
            turn.point = k;
            turn.floor = p[k].floor;
            turn.text = turnWord(turnedDeg);
            if (const BundlePlace* landmark = landmarkNear(places, p[k].floor, p[k].x, p[k].y, options.landmarkDistance)) {
                turn.text += " at " + landmark->name;
                turn.landmark = landmark->name;
            }
            out.push_back(turn);
        }
        i = end;
    }
    flushWalk(last);
    RouteInstruction arrive;
    arrive.kind = InstructionKind::Arrive;
    arrive.point = last;
    arrive.floor = p[last].floor;
    arrive.text = destinationName.empty() ? "arrive at the destination" : "arrive at " + destinationName;
    out.push_back(arrive);
    return out;
}

}  // namespace libfloor::rt
