// SPDX-License-Identifier: GPL-3.0-or-later
#include "bar_polygons.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace libfloor::geojson {

Bar barOf(const std::vector<Vec2>& ring) {
    Bar best;
    double bestArea = std::numeric_limits<double>::infinity();
    double twiceArea = 0.0;
    for (std::size_t i = 0; i < ring.size(); ++i) twiceArea += cross(ring[i], ring[(i + 1) % ring.size()]);
    for (std::size_t i = 0; i < ring.size(); ++i) {
        const Vec2 edge = ring[(i + 1) % ring.size()] - ring[i];
        const double edgeLength = length(edge);
        if (edgeLength <= 0.0) continue;
        const Vec2 u = edge * (1.0 / edgeLength);
        const Vec2 n = perpendicularLeft(u);
        double uMin = std::numeric_limits<double>::infinity(), uMax = -uMin, nMin = uMin, nMax = -uMin;
        for (const Vec2 p : ring) {
            uMin = std::min(uMin, dot(p, u));
            uMax = std::max(uMax, dot(p, u));
            nMin = std::min(nMin, dot(p, n));
            nMax = std::max(nMax, dot(p, n));
        }
        const double area = (uMax - uMin) * (nMax - nMin);
        if (!(area < bestArea - 1e-12)) continue;  // the first edge wins a tie
        bestArea = area;
        Vec2 along = u, across = n;
        double aMin = uMin, aMax = uMax, cMin = nMin, cMax = nMax;
        if (nMax - nMin > uMax - uMin) {  // the long axis is across this edge
            along = n;
            across = u;
            std::swap(aMin, cMin);
            std::swap(aMax, cMax);
        }
        const double middle = (cMin + cMax) / 2.0;
        best.start = along * aMin + across * middle;
        best.end = along * aMax + across * middle;
        best.thickness = cMax - cMin;
    }
    if (!ring.empty() && distance(best.end, ring.front()) < distance(best.start, ring.front())) std::swap(best.start, best.end);
    best.fill = bestArea > 0.0 ? std::abs(twiceArea) / 2.0 / bestArea : 0.0;
    return best;
}

}  // namespace libfloor::geojson
