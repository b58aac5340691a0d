// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/localizer/observation_likelihoods.hpp>

#include <libfloor_rt/portable_math.hpp>
#include <libfloor_rt/sensors/angles.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace libfloor::rt {

RegionLogDensity::RegionLogDensity(double halfWidthIn) noexcept
    : halfWidth(halfWidthIn), logPeak(portable::log(0.5 * (1.0 / (2.0 * halfWidthIn)))),
      sigmaSquared((2.0 * halfWidthIn / std::sqrt(2.0 * std::numbers::pi)) * (2.0 * halfWidthIn / std::sqrt(2.0 * std::numbers::pi))) {}

double RegionLogDensity::operator()(double offset) const noexcept {
    if (offset < halfWidth) return logPeak;
    const double tail = offset - halfWidth;
    // ½ N(tail | 0, σ²) = ½ · height · exp(−tail²/2σ²), since the Gaussian's peak is `height`.
    return logPeak - 0.5 * tail * tail / sigmaSquared;
}

double regionLogDensity(double offset, double halfWidth) noexcept { return RegionLogDensity(halfWidth)(offset); }

double compassLogLikelihood(double particleHeading, double compassHeading, const RegionLogDensity& density) noexcept {
    // The signed difference in [−π, π) without atan2 (this runs per particle and update).
    constexpr double kTwoPi = 2.0 * std::numbers::pi;
    const double d = compassHeading - particleHeading;
    return density(std::abs(d - kTwoPi * std::floor((d + std::numbers::pi) / kTwoPi)));
}

double compassLogLikelihood(double particleHeading, double compassHeading, double width) noexcept {
    return compassLogLikelihood(particleHeading, compassHeading, RegionLogDensity(0.5 * width));
}

double activityLikelihood(Activity activity, NavSurfaceClass ground, double climbM, double kappaMatch) noexcept {
    const bool onStairs = ground == NavSurfaceClass::Stair || ground == NavSurfaceClass::Escalator;
    bool fits = false;
    switch (activity) {
        case Activity::Standing:
        case Activity::Walking: fits = !onStairs; break;
        case Activity::StairsUp: fits = onStairs && climbM >= -0.05; break;
        case Activity::StairsDown: fits = onStairs && climbM <= 0.05; break;
    }
    return fits ? kappaMatch : 1.0 - kappaMatch;
}

double wifiQuality(const WifiObservation& observation, double minDbm, double maxDbm) noexcept {
    if (observation.readings.empty() || !(maxDbm > minDbm)) return 0.0;
    double sum = 0.0;
    for (const ApReading& r : observation.readings) sum += r.rssi;
    const double mean = sum / static_cast<double>(observation.readings.size());
    return std::clamp((mean - minDbm) / (maxDbm - minDbm), 0.0, 1.0);
}

double logDistanceRssi(double txPower, double exponent, double distanceM) noexcept {
    return txPower - 10.0 * exponent * portable::log10(std::max(distanceM, 0.5));
}

}  // namespace libfloor::rt
