// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/simulation/imu_synthesis.hpp>

#include <libfloor_rt/portable_math.hpp>

#include <cmath>
#include <numbers>

namespace libfloor::rt {

namespace {

constexpr double kDifferenceS = 0.001;

Vector3 rotationVectorOf(const Quaternion& q) {
    const Quaternion u = q.w < 0.0 ? Quaternion{-q.w, -q.x, -q.y, -q.z} : q;  // shorter arc
    const double s = std::sqrt(u.x * u.x + u.y * u.y + u.z * u.z);
    if (s < 1e-15) return {2.0 * u.x, 2.0 * u.y, 2.0 * u.z};
    const double angle = 2.0 * portable::atan2(s, u.w);
    return Vector3{u.x, u.y, u.z} * (angle / s);
}

}  // namespace

double quantize(double value, double step) noexcept {
    // Divide by the integer scale (not multiply by step) so that the result is the double
    // nearest to the decimal value, which the log writes in its short form.
    const double scale = std::round(1.0 / step);
    return std::round(value * scale) / scale;
}

Vector3 walkerAcceleration(const Trajectory& trajectory, double tS) {
    const TrajectoryState s = trajectory.at(tS);
    Vector3 a{0.0, 0.0, s.verticalAccelMps2};
    const Vector3 forward{portable::cos(s.headingRad), portable::sin(s.headingRad), 0.0};
    const Vector3 left{-forward[1], forward[0], 0.0};
    if (s.gaitPhase >= 0.0) {
        const double phi = 2.0 * std::numbers::pi * s.gaitPhase;
        a[2] += s.gaitAmplitude * (portable::sin(phi) + 0.3 * portable::sin(2.0 * phi));
        a = a + forward * (0.35 * s.gaitAmplitude * portable::sin(2.0 * phi));
    }
    if (s.speedMps > 0.0) {
        const double before = trajectory.at(tS - kDifferenceS).headingRad;
        const double after = trajectory.at(tS + kDifferenceS).headingRad;
        a = a + left * (s.speedMps * (after - before) / (2.0 * kDifferenceS));
    }
    return a;
}

Vector3 bodyRate(const Trajectory& trajectory, const PhonePoseModel& pose, double tS) {
    const double t0 = tS - kDifferenceS;
    const double t1 = tS + kDifferenceS;
    const Quaternion q0 = pose.orientation(trajectory.at(t0), t0);
    const Quaternion q1 = pose.orientation(trajectory.at(t1), t1);
    // q1 = q0 ⊗ Δq: Δq in the body frame, the convention of OrientationFilter.
    return rotationVectorOf(conjugate(q0) * q1) * (1.0 / (t1 - t0));
}

void synthesizeImu(const Trajectory& trajectory, const PhonePoseModel& pose, const ImuOptions& options, double endS,
                   SimRandom& random, SensorEventLog& out) {
    const Vector3 accelBias{options.accelBiasSigma * random.normal(), options.accelBiasSigma * random.normal(),
                            options.accelBiasSigma * random.normal()};
    const Vector3 gyroBias{options.gyroBiasSigma * random.normal(), options.gyroBiasSigma * random.normal(),
                           options.gyroBiasSigma * random.normal()};
    if (!(options.rateHz > 0.0) || !(options.rateJitter >= 0.0 && options.rateJitter < 1.0)) return;
    const double interval = 1.0 / options.rateHz;
    for (double t = 0.0; t <= endS; t += interval * (1.0 + options.rateJitter * random.uniform(-1.0, 1.0))) {
        const TrajectoryState state = trajectory.at(t);
        const Quaternion toDevice = conjugate(pose.orientation(state, t));
        const Vector3 world = walkerAcceleration(trajectory, t) + Vector3{0.0, 0.0, options.gravity};
        Vector3 a = rotate(toDevice, world) + accelBias;
        Vector3 w = bodyRate(trajectory, pose, t) + gyroBias;
        for (int i = 0; i < 3; ++i) {
            a[static_cast<std::size_t>(i)] = quantize(a[static_cast<std::size_t>(i)] + options.accelNoise * random.normal(), 1e-4);
            w[static_cast<std::size_t>(i)] = quantize(w[static_cast<std::size_t>(i)] + options.gyroNoise * random.normal(), 1e-5);
        }
        const SensorTime time{static_cast<std::int64_t>(std::floor(t * 1000.0)), std::llround(t * 1e9)};
        out.events.emplace_back(AccelerometerEvent{time, a});
        out.events.emplace_back(GyroscopeEvent{time, w});
    }
}

}  // namespace libfloor::rt
