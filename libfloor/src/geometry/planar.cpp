// SPDX-License-Identifier: GPL-3.0-or-later
#include "geometry/planar.hpp"

#include <algorithm>
#include <cmath>

namespace libfloor::detail {

double signedArea(const Ring& ring) {
    double twiceArea = 0.0;
    for (std::size_t i = 0; i < ring.size(); ++i) {
        twiceArea += cross(ring[i], ring[(i + 1) % ring.size()]);
    }
    return 0.5 * twiceArea;
}

std::optional<Vec2> intersectLines(Vec2 p, Vec2 dp, Vec2 q, Vec2 dq, double minSine) {
    const double denominator = cross(dp, dq);
    if (std::abs(denominator) <= minSine * length(dp) * length(dq)) {
        return std::nullopt;
    }
    const double s = cross(q - p, dq) / denominator;
    return p + dp * s;
}

Ring withoutDuplicatePoints(const Ring& ring, double tolerance) {
    Ring result;
    for (const Vec2& point : ring) {
        if (result.empty() || distance(result.back(), point) > tolerance) {
            result.push_back(point);
        }
    }
    while (result.size() > 1 && distance(result.back(), result.front()) <= tolerance) {
        result.pop_back();
    }
    return result;
}

bool allFinite(const Ring& ring) {
    for (const Vec2& point : ring) {
        if (!isFinite(point)) {
            return false;
        }
    }
    return true;
}

Vec2 normalized(Vec2 v) {
    const double norm = length(v);
    return norm > 0.0 ? v * (1.0 / norm) : Vec2{};
}

}  // namespace libfloor::detail
