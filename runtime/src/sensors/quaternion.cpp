// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/sensors/quaternion.hpp>

#include <libfloor_rt/portable_math.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace libfloor::rt {

Quaternion operator*(const Quaternion& a, const Quaternion& b) noexcept {
    return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,
            a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
            a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
            a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}

Quaternion conjugate(const Quaternion& q) noexcept { return {q.w, -q.x, -q.y, -q.z}; }

Quaternion normalized(const Quaternion& q) noexcept {
    const double n = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
    if (!(n > 1e-12) || !std::isfinite(n)) return {};
    return {q.w / n, q.x / n, q.y / n, q.z / n};
}

Quaternion fromAxisAngle(const Vector3& axis, double angle) noexcept {
    const double s = portable::sin(angle / 2.0);
    return normalized({portable::cos(angle / 2.0), axis[0] * s, axis[1] * s, axis[2] * s});
}

Quaternion fromRotationVector(const Vector3& v) noexcept {
    const double angle = norm(v);
    if (angle < 1e-9) return normalized({1.0, v[0] / 2.0, v[1] / 2.0, v[2] / 2.0});
    return fromAxisAngle(v * (1.0 / angle), angle);
}

Quaternion rotationBetween(const Vector3& from, const Vector3& to) noexcept {
    const double c = std::clamp(dot(from, to), -1.0, 1.0);
    const Vector3 axis = cross(from, to);
    if (c < -0.999999) {
        // Opposite vectors: any axis perpendicular to `from` does.
        const Vector3 helper = std::abs(from[0]) < 0.9 ? Vector3{1.0, 0.0, 0.0} : Vector3{0.0, 1.0, 0.0};
        return fromAxisAngle(normalizedOr(cross(from, helper), {0.0, 0.0, 1.0}), std::numbers::pi);
    }
    // Half-angle form: q = (1 + c, from × to), normalized.
    return normalized({1.0 + c, axis[0], axis[1], axis[2]});
}

Quaternion slerp(const Quaternion& a, const Quaternion& bIn, double t) noexcept {
    Quaternion b = bIn;
    double c = a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;
    if (c < 0.0) {
        b = {-b.w, -b.x, -b.y, -b.z};
        c = -c;
    }
    double wa = 1.0 - t;
    double wb = t;
    if (c < 0.9995) {
        const double theta = portable::acos(std::clamp(c, -1.0, 1.0));
        const double s = portable::sin(theta);
        wa = portable::sin((1.0 - t) * theta) / s;
        wb = portable::sin(t * theta) / s;
    }
    return normalized({wa * a.w + wb * b.w, wa * a.x + wb * b.x, wa * a.y + wb * b.y, wa * a.z + wb * b.z});
}

Vector3 rotate(const Quaternion& q, const Vector3& v) noexcept {
    // v' = v + 2w (u × v) + 2 u × (u × v), u = vector part.
    const Vector3 u{q.x, q.y, q.z};
    const Vector3 t = cross(u, v) * 2.0;
    return v + t * q.w + cross(u, t);
}

double angleOf(const Quaternion& q) noexcept {
    return 2.0 * portable::acos(std::clamp(std::abs(q.w), 0.0, 1.0));
}

}  // namespace libfloor::rt
