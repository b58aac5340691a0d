// SPDX-License-Identifier: Apache-2.0
#pragma once

// The few 3-vector operations the sensor pipeline needs (the runtime has no linear-algebra
// dependency).

#include <array>
#include <cmath>

namespace libfloor::rt {

using Vector3 = std::array<double, 3>;

constexpr Vector3 operator+(const Vector3& a, const Vector3& b) noexcept { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
constexpr Vector3 operator-(const Vector3& a, const Vector3& b) noexcept { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
constexpr Vector3 operator*(const Vector3& a, double s) noexcept { return {a[0] * s, a[1] * s, a[2] * s}; }
constexpr Vector3 operator*(double s, const Vector3& a) noexcept { return a * s; }

constexpr double dot(const Vector3& a, const Vector3& b) noexcept { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

constexpr Vector3 cross(const Vector3& a, const Vector3& b) noexcept {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

inline double norm(const Vector3& a) noexcept { return std::sqrt(dot(a, a)); }

// The unit vector along `a`, or `fallback` when `a` is (almost) zero or not finite.
inline Vector3 normalizedOr(const Vector3& a, const Vector3& fallback) noexcept {
    const double n = norm(a);
    if (!(n > 1e-12) || !std::isfinite(n)) return fallback;
    return a * (1.0 / n);
}

inline bool isFinite(const Vector3& a) noexcept {
    return std::isfinite(a[0]) && std::isfinite(a[1]) && std::isfinite(a[2]);
}

}  // namespace libfloor::rt
