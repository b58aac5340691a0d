// SPDX-License-Identifier: Apache-2.0
#include "funnel.hpp"

#include <algorithm>
#include <cmath>

namespace libfloor::rt::detail {
namespace {

// > 0 when c lies left of the line a -> b.
double orient(Point2 a, Point2 b, Point2 c) { return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x); }

bool same(Point2 a, Point2 b) { return std::abs(a.x - b.x) < 1e-9 && std::abs(a.y - b.y) < 1e-9; }

}  // namespace

Portal shrinkPortal(Portal portal, bool leftIsCorner, bool rightIsCorner, double clearance) {
    const double dx = portal.left.x - portal.right.x, dy = portal.left.y - portal.right.y;
    const double width = std::sqrt(dx * dx + dy * dy);
    if (width <= 0.0 || clearance <= 0.0 || (!leftIsCorner && !rightIsCorner)) return portal;
    const double margins = clearance * ((leftIsCorner ? 1.0 : 0.0) + (rightIsCorner ? 1.0 : 0.0));
    double leftCut = leftIsCorner ? clearance : 0.0, rightCut = rightIsCorner ? clearance : 0.0;
    if (margins >= width) {
        // Too narrow for the margins: keep the point that is equally far from both corners
        // (or the free end when only one end is a corner).
        leftCut = leftIsCorner ? (rightIsCorner ? width / 2 : width) : 0.0;
        rightCut = width - leftCut;
    }
    const double ux = dx / width, uy = dy / width;
    Portal shrunk;
    shrunk.right = {portal.right.x + ux * rightCut, portal.right.y + uy * rightCut};
    shrunk.left = {portal.left.x - ux * leftCut, portal.left.y - uy * leftCut};
    return shrunk;
}

std::vector<FunnelCorner> pullString(Point2 start, Point2 end, std::span<const Portal> portals) {
    // Portal 0 is the start and portal n + 1 the end, both degenerate.
    const std::size_t n = portals.size() + 2;
    auto left = [&](std::size_t i) { return i == 0 ? start : i == n - 1 ? end : portals[i - 1].left; };
    auto right = [&](std::size_t i) { return i == 0 ? start : i == n - 1 ? end : portals[i - 1].right; };

    std::vector<FunnelCorner> corners{{start, 0}};
    Point2 apex = start, funnelLeft = start, funnelRight = start;
    std::size_t apexIndex = 0, leftIndex = 0, rightIndex = 0;
    // Each restart moves the apex forward, so the loop ends after O(n²) steps at worst.
    for (std::size_t i = 1; i < n; ++i) {
        const Point2 l = left(i), r = right(i);
        // Right side: the new right end must not be right of the funnel's right edge.
        if (orient(apex, funnelRight, r) >= 0.0) {
            if (same(apex, funnelRight) || orient(apex, funnelLeft, r) < 0.0) {
                funnelRight = r;
                rightIndex = i;
            } else {
                // It crosses the left edge: the left end is a corner of the path.
                apex = funnelLeft;
                apexIndex = leftIndex;
                if (!same(corners.back().point, apex)) corners.push_back({apex, apexIndex, true});
                funnelLeft = funnelRight = apex;
                leftIndex = rightIndex = apexIndex;
                i = apexIndex;
                continue;
            }
        }
        if (orient(apex, funnelLeft, l) <= 0.0) {
            if (same(apex, funnelLeft) || orient(apex, funnelRight, l) > 0.0) {
                funnelLeft = l;
                leftIndex = i;
            } else {
                apex = funnelRight;
                apexIndex = rightIndex;
                if (!same(corners.back().point, apex)) corners.push_back({apex, apexIndex, false});
                funnelLeft = funnelRight = apex;
                leftIndex = rightIndex = apexIndex;
                i = apexIndex;
                continue;
            }
        }
    }
    if (!same(corners.back().point, end) || corners.size() == 1) corners.push_back({end, n - 1, false});
    else corners.back().portal = n - 1;
    return corners;
}

}  // namespace libfloor::rt::detail
