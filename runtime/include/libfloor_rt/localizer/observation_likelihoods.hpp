// SPDX-License-Identifier: Apache-2.0
#pragma once

// The evaluation terms of the filter (thesis 4.5, final system L12684-12692) as plain functions
// of one particle and one observation, in log form so that a product of many terms never
// underflows. The filter multiplies them (adds the logs) per particle.

#include <libfloor_rt/nav_surface_class.hpp>
#include <libfloor_rt/sensors/activity_detector.hpp>
#include <libfloor_rt/sensors/wifi_observation.hpp>

namespace libfloor::rt {

// log R(x | µ, r_a) of (2.19)-(2.21): uniform within ±halfWidth of the mean, Gaussian tails of
// σ = 2 r_a / √(2π) outside, continuous at the border. `offset` = |x − µ|.
double regionLogDensity(double offset, double halfWidth) noexcept;
// The same with the constants of one half width worked out once (the same bits): for a term
// evaluated per particle.
struct RegionLogDensity {
    explicit RegionLogDensity(double halfWidth) noexcept;
    double operator()(double offset) const noexcept;
    double halfWidth;
    double logPeak;       // log(height / 2)
    double sigmaSquared;  // σ²
};

// eCompass: the particle's walking direction against the compass heading, (2.21) with the
// full `width` (60° in the final system).
double compassLogLikelihood(double particleHeading, double compassHeading, double width) noexcept;
// With RegionLogDensity(width / 2) made once.
double compassLogLikelihood(double particleHeading, double compassHeading, const RegionLogDensity& density) noexcept;

// Activity against ground type ((2.80) as reconstructed, L2895-2906): κ_match when the detected
// activity fits the ground the particle walked on (stairs going the right way up or down, or
// level ground for standing and walking), 1 − κ_match otherwise. `climbM`: the particle's
// height change in this update.
double activityLikelihood(Activity activity, NavSurfaceClass ground, double climbM, double kappaMatch) noexcept;

// (5.2): the mean RSSI of the seen APs mapped onto [0, 1] between minDbm and maxDbm.
double wifiQuality(const WifiObservation& observation, double minDbm, double maxDbm) noexcept;

// Log-distance prediction of a beacon at distance d (metres, at least 0.5 m).
double logDistanceRssi(double txPower, double exponent, double distanceM) noexcept;

// Gaussian log density without its constant: −d² / (2σ²).
inline double gaussianLog(double residual, double sigma) noexcept { return -0.5 * (residual * residual) / (sigma * sigma); }

}  // namespace libfloor::rt
