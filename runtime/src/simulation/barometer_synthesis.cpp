// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/simulation/barometer_synthesis.hpp>

#include <libfloor_rt/portable_math.hpp>
#include <libfloor_rt/sensors/barometric_altimeter.hpp>
#include <libfloor_rt/simulation/imu_synthesis.hpp>

#include <cmath>

namespace libfloor::rt {

void synthesizeBarometer(const Trajectory& trajectory, double groundAltitudeM, const BarometerOptions& options, double endS,
                         SimRandom& random, SensorEventLog& out) {
    const double seaLevel = StandardAtmosphere::kP0 + options.seaLevelSigmaHpa * random.normal();
    const double driftPerS = options.driftSigmaHpaPerHour * random.normal() / 3600.0;
    const auto truePressure = [&](double t) {
        const double altitude = groundAltitudeM + trajectory.at(t).position.z + options.phoneHeightM;
        return pressureFromAltitude(altitude, seaLevel) + driftPerS * t;
    };
    if (!(options.rateHz > 0.0) || !(options.lagS > 0.0)) return;
    const double interval = 1.0 / options.rateHz;
    double t = random.uniform(0.0, interval);
    double lagged = truePressure(t);
    double lagT = t;  // the time `lagged` refers to
    for (; t <= endS; t += interval * random.uniform(0.97, 1.03)) {
        // The lag integrated on the true signal in 10 ms steps, so it does not depend on the rate.
        while (lagT + 0.01 < t) {
            lagT += 0.01;
            lagged += (1.0 - portable::exp(-0.01 / options.lagS)) * (truePressure(lagT) - lagged);
        }
        lagged += (1.0 - portable::exp(-(t - lagT) / options.lagS)) * (truePressure(t) - lagged);
        lagT = t;
        const double reading = quantize(lagged + options.noiseHpa * random.normal(), options.resolutionHpa);
        out.events.emplace_back(BarometerEvent{{static_cast<std::int64_t>(std::floor(t * 1000.0)), std::llround(t * 1e9)}, reading});
    }
}

}  // namespace libfloor::rt
