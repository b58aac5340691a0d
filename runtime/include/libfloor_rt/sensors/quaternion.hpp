// SPDX-License-Identifier: Apache-2.0
#pragma once

// Unit quaternions for device orientation: q rotates device-frame vectors into the world frame
// (world z up, along the reaction to gravity).

#include <libfloor_rt/sensors/vector3.hpp>

namespace libfloor::rt {

struct Quaternion {
    double w = 1.0;
    double x = 0.0;
    double y = 0.0;
    double z = 0.0;
};

Quaternion operator*(const Quaternion& a, const Quaternion& b) noexcept;  // Hamilton product
Quaternion conjugate(const Quaternion& q) noexcept;
Quaternion normalized(const Quaternion& q) noexcept;  // identity when q is degenerate

// Rotation by `angle` radians about the unit vector `axis`.
Quaternion fromAxisAngle(const Vector3& axis, double angle) noexcept;

// The rotation of the rotation vector `v` (axis times angle in radians); small angles are exact
// to double precision.
Quaternion fromRotationVector(const Vector3& v) noexcept;

// The shortest rotation that turns unit vector `from` onto unit vector `to`.
Quaternion rotationBetween(const Vector3& from, const Vector3& to) noexcept;

// Spherical interpolation from `a` (t = 0) to `b` (t = 1) along the shorter arc.
Quaternion slerp(const Quaternion& a, const Quaternion& b, double t) noexcept;

Vector3 rotate(const Quaternion& q, const Vector3& v) noexcept;

// The rotation angle of q in [0, π].
double angleOf(const Quaternion& q) noexcept;

}  // namespace libfloor::rt
