// SPDX-License-Identifier: GPL-3.0-or-later
#include <libfloor/nav/walkable_surface.hpp>

#include <algorithm>
#include <cmath>

namespace libfloor {
namespace {

// Inverse of the bilinear map of the quad a, b, c, d (parameters u along a→b, v along a→d).
std::pair<double, double> inverseBilinear(Vec2 a, Vec2 b, Vec2 c, Vec2 d, Vec2 p) {
    const Vec2 e = b - a;
    const Vec2 f = d - a;
    const Vec2 g = a - b + c - d;
    const Vec2 h = p - a;
    const double k2 = cross(g, f);
    const double k1 = cross(e, f) + cross(h, g);
    const double k0 = cross(h, e);
    auto uFor = [&](double v) {
        const Vec2 denominator = e + g * v;
        const Vec2 numerator = h - f * v;
        return std::abs(denominator.x) > std::abs(denominator.y) ? numerator.x / denominator.x
                                                                 : numerator.y / denominator.y;
    };
    double v = 0.0;
    if (std::abs(k2) < 1e-12 * std::max(1.0, std::abs(k1))) {
        v = std::abs(k1) > 0.0 ? -k0 / k1 : 0.0;
        return {uFor(v), v};
    }
    const double w = std::sqrt(std::max(0.0, k1 * k1 - 4.0 * k0 * k2));
    v = (-k1 - w) / (2.0 * k2);
    double u = uFor(v);
    if (u < -1e-6 || u > 1.0 + 1e-6 || v < -1e-6 || v > 1.0 + 1e-6) {
        v = (-k1 + w) / (2.0 * k2);
        u = uFor(v);
    }
    return {u, v};
}

}  // namespace

double surfaceHeightAt(const SurfaceRegion& region, Vec2 point) {
    if (!region.slope) return region.z;
    const std::array<Vec3, 4>& q = *region.slope;
    auto [u, v] = inverseBilinear(xy(q[0]), xy(q[1]), xy(q[2]), xy(q[3]), point);
    if (!std::isfinite(u) || !std::isfinite(v)) return region.z;
    u = std::clamp(u, 0.0, 1.0);
    v = std::clamp(v, 0.0, 1.0);
    return (1 - u) * (1 - v) * q[0].z + u * (1 - v) * q[1].z + u * v * q[2].z + (1 - u) * v * q[3].z;
}

std::string_view toString(SurfaceClass surfaceClass) {
    switch (surfaceClass) {
        case SurfaceClass::Floor: return "floor";
        case SurfaceClass::Stair: return "stair";
        case SurfaceClass::Landing: return "landing";
        case SurfaceClass::Door: return "door";
        case SurfaceClass::Outdoor: return "outdoor";
        case SurfaceClass::Elevator: return "elevator";
        case SurfaceClass::Escalator: return "escalator";
        case SurfaceClass::Ramp: return "ramp";
    }
    return "unknown";
}

}  // namespace libfloor
