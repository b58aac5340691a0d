// SPDX-License-Identifier: Apache-2.0
#pragma once

// What the simulated walker does, before any timing: straight pieces of walking on level floor
// or on stairs, standing still, turning on the spot, and elevator rides. A plan comes from the
// navigation-mesh route between waypoints (nav_mesh_route.hpp) or, for tests and hand-made
// scenes, from straight lines between 3D waypoints (straightWalkPlan).

#include <cstdint>
#include <span>
#include <vector>

namespace libfloor::rt {

// A place on the walkable ground: building frame, metres; z the absolute height of the ground
// under the walker; floor the bundle's floor index.
struct SimPoint {
    double x = 0.0;
    double y = 0.0;
    double z = 0.0;
    int floor = 0;
};

enum class SimGround : std::uint8_t { Floor, Stairs };

enum class PlanItemKind : std::uint8_t {
    Walk,      // straight to `to` on `ground`
    Dwell,     // stand still for durationS
    Turn,      // turn on the spot by turnRad (counter-clockwise positive) at turnRateRadS
    Elevator,  // ride from the current position to `to` (same x, y; another floor)
};

struct PlanItem {
    PlanItemKind kind = PlanItemKind::Walk;
    SimPoint to;
    SimGround ground = SimGround::Floor;
    double durationS = 0.0;
    double turnRad = 0.0;
    double turnRateRadS = 0.0;
};

struct WalkPlan {
    SimPoint start;
    double startHeadingRad = 0.0;  // counter-clockwise from the plan's +x axis
    std::vector<PlanItem> items;

    void walk(const SimPoint& to, SimGround ground) { items.push_back({PlanItemKind::Walk, to, ground}); }
    void dwell(double seconds) { items.push_back({PlanItemKind::Dwell, {}, SimGround::Floor, seconds}); }
    void turn(double radians, double rateRadS) {
        items.push_back({PlanItemKind::Turn, {}, SimGround::Floor, 0.0, radians, rateRadS});
    }
    void elevator(const SimPoint& to) { items.push_back({PlanItemKind::Elevator, to}); }
};

enum class FloorChange : std::uint8_t { Any, Stairs, Elevator };

// One stop of a walk: where to go, how long to stay, and (for the leg towards it) which way to
// change floors.
struct SimWaypoint {
    SimPoint point;
    double dwellS = 0.0;
    FloorChange via = FloorChange::Any;
};

// Straight lines between the waypoints, no map: a leg whose height changes is stairs, a leg
// marked `Elevator` is a ride at the previous waypoint followed by a walk on the new floor.
// The first waypoint is the start; the start heading points along the first leg.
WalkPlan straightWalkPlan(std::span<const SimWaypoint> waypoints);

// Horizontal length of the plan's walking pieces, metres.
double planWalkLength(const WalkPlan& plan);

}  // namespace libfloor::rt
