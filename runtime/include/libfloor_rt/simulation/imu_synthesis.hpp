// SPDX-License-Identifier: Apache-2.0
#pragma once

// Accelerometer and gyroscope readings of the phone along a trajectory, in the Android device
// frame, on a slightly irregular sampling clock (both sensors share the timestamps, as on most
// phones).
//  - Accelerometer: the reaction to gravity plus the walker's linear acceleration, rotated into
//    the device: with every step a heel-strike profile, vertical A·(sin 2πφ + 0.3·sin 4πφ)
//    and forward 0.35·A·sin 4πφ (φ the phase within the step, A drawn per step; both zero at
//    the step's ends, so that starting and stopping add no half-wave), the centripetal
//    acceleration in corners and the elevator's acceleration; plus a constant bias and white
//    noise per axis.
//  - Gyroscope: the body-frame rotation rate of the phone's orientation (heading changes, the
//    hand's wander, the step pitch), by central differences of the orientation, plus bias and
//    white noise.
// Values are rounded (1e-4 m/s², 1e-5 rad/s) as a phone's sensors quantize them; the sensor
// clock (sensorNs) is the exact sample time.

#include <libfloor_rt/sensors/sensor_events.hpp>
#include <libfloor_rt/simulation/phone_pose.hpp>
#include <libfloor_rt/simulation/sim_random.hpp>
#include <libfloor_rt/simulation/trajectory.hpp>

namespace libfloor::rt {

struct ImuOptions {
    double rateHz = 100.0;
    double rateJitter = 0.1;         // relative, uniform, per sample interval
    double accelNoise = 0.05;        // σ, m/s² per axis
    double gyroNoise = 0.003;        // σ, rad/s per axis
    double accelBiasSigma = 0.03;    // m/s², drawn once per walk
    double gyroBiasSigma = 0.0005;   // rad/s (≈1.7 °/min drift), drawn once per walk
    double gravity = 9.80665;
};

// Appends the readings from 0 to `endS` to `out` (unsorted with respect to other sensors).
void synthesizeImu(const Trajectory& trajectory, const PhonePoseModel& pose, const ImuOptions& options, double endS,
                   SimRandom& random, SensorEventLog& out);

// The world-frame linear acceleration (without gravity) of the walker at tS.
Vector3 walkerAcceleration(const Trajectory& trajectory, double tS);

// Body-frame rotation rate of `orientation` at tS, rad/s (central difference over ±1 ms).
Vector3 bodyRate(const Trajectory& trajectory, const PhonePoseModel& pose, double tS);

// Rounds to a multiple of `step` (a sensor's resolution).
double quantize(double value, double step) noexcept;

}  // namespace libfloor::rt
