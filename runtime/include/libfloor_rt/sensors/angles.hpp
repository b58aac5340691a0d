// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <libfloor_rt/portable_math.hpp>

#include <cmath>
#include <numbers>

namespace libfloor::rt {

inline constexpr double kDegToRad = std::numbers::pi / 180.0;
inline constexpr double kRadToDeg = 180.0 / std::numbers::pi;

// The signed difference β − α in (−π, π], thesis (2.53).
inline double angleDifference(double alpha, double beta) noexcept {
    return portable::atan2(portable::sin(beta - alpha), portable::cos(beta - alpha));
}

inline double wrapAngle(double a) noexcept { return angleDifference(0.0, a); }

}  // namespace libfloor::rt
