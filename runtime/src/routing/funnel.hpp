// SPDX-License-Identifier: Apache-2.0
#pragma once

// String pulling (the funnel algorithm, thesis 3.6.3 after [HS94; Kal10b]): the shortest 2D
// polyline from a start to an end point that crosses a sequence of portals, each within its
// segment. Portals are given as seen walking through them: `left` on the walker's left.

#include <cstddef>
#include <span>
#include <vector>

namespace libfloor::rt::detail {

struct Point2 {
    double x = 0.0;
    double y = 0.0;
};

struct Portal {
    Point2 left;
    Point2 right;
};

struct FunnelCorner {
    Point2 point;
    std::size_t portal = 0;  // 0: the start; i: portals[i - 1]; portals.size() + 1: the end
    bool onLeft = false;     // which end of that portal (start and end: false)
};

// The corners of the shortest path: start, the portal ends it bends around, end.
std::vector<FunnelCorner> pullString(Point2 start, Point2 end, std::span<const Portal> portals);

// A portal shrunk by `clearance` at each end that is a wall corner (a boundary vertex), so that
// the path keeps that far from it; a portal narrower than the margins becomes its midpoint.
Portal shrinkPortal(Portal portal, bool leftIsCorner, bool rightIsCorner, double clearance);

}  // namespace libfloor::rt::detail
