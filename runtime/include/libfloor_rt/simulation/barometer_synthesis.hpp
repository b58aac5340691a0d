// SPDX-License-Identifier: Apache-2.0
#pragma once

// Barometer readings along a trajectory: the standard-atmosphere pressure (thesis 2.71) at the
// phone's absolute altitude, over a sea-level pressure that differs per walk (weather) and
// drifts linearly (≈1 hPa an hour, thesis L11000), through the sensor's lag (a first-order lag
// of 2.5 s, between the 2.1 s and 3.4 s the thesis measured), plus noise and the sensor's
// resolution.

#include <libfloor_rt/sensors/sensor_events.hpp>
#include <libfloor_rt/simulation/sim_random.hpp>
#include <libfloor_rt/simulation/trajectory.hpp>

namespace libfloor::rt {

struct BarometerOptions {
    double rateHz = 25.0;
    double lagS = 2.5;
    double noiseHpa = 0.012;
    double resolutionHpa = 0.001;
    double seaLevelSigmaHpa = 8.0;       // weather, per walk
    double driftSigmaHpaPerHour = 1.0;   // per walk
    double phoneHeightM = 1.2;
};

void synthesizeBarometer(const Trajectory& trajectory, double groundAltitudeM, const BarometerOptions& options, double endS,
                         SimRandom& random, SensorEventLog& out);

}  // namespace libfloor::rt
