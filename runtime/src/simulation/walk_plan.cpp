// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/simulation/walk_plan.hpp>

#include <libfloor_rt/portable_math.hpp>

#include <cmath>

namespace libfloor::rt {

WalkPlan straightWalkPlan(std::span<const SimWaypoint> waypoints) {
    WalkPlan plan;
    if (waypoints.empty()) return plan;
    plan.start = waypoints.front().point;
    SimPoint at = plan.start;
    bool headingSet = false;
    if (waypoints.front().dwellS > 0.0) plan.dwell(waypoints.front().dwellS);
    for (std::size_t i = 1; i < waypoints.size(); ++i) {
        const SimWaypoint& w = waypoints[i];
        if (w.via == FloorChange::Elevator && w.point.floor != at.floor) {
            SimPoint cabin = at;
            cabin.z = w.point.z;
            cabin.floor = w.point.floor;
            plan.elevator(cabin);
            at = cabin;
        }
        const double dx = w.point.x - at.x;
        const double dy = w.point.y - at.y;
        if (portable::hypot(dx, dy) > 1e-9) {
            if (!headingSet) {
                plan.startHeadingRad = portable::atan2(dy, dx);
                headingSet = true;
            }
            const bool climbs = std::abs(w.point.z - at.z) > 0.05;
            plan.walk(w.point, climbs ? SimGround::Stairs : SimGround::Floor);
        }
        at = w.point;
        if (w.dwellS > 0.0) plan.dwell(w.dwellS);
    }
    return plan;
}

double planWalkLength(const WalkPlan& plan) {
    double length = 0.0;
    SimPoint at = plan.start;
    for (const PlanItem& item : plan.items) {
        if (item.kind == PlanItemKind::Walk) {
            length += portable::hypot(item.to.x - at.x, item.to.y - at.y);
            at = item.to;
        } else if (item.kind == PlanItemKind::Elevator) {
            at = item.to;
        }
    }
    return length;
}

}  // namespace libfloor::rt
