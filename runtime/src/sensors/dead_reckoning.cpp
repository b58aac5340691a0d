// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/sensors/dead_reckoning.hpp>

#include <libfloor_rt/portable_math.hpp>
#include <libfloor_rt/sensors/rotation_heading.hpp>
#include <libfloor_rt/sensors/turn_detector.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace libfloor::rt {

namespace {

// The sensor clock only if every inertial event has it: accelerometer and gyroscope must share
// one clock for the orientation filter.
bool allInertialOnSensorClock(const SensorEventLog& log) {
    bool any = false;
    for (const SensorEvent& e : log.events) {
        if (std::holds_alternative<AccelerometerEvent>(e) || std::holds_alternative<GyroscopeEvent>(e)) {
            if (!timeOf(e).sensorNs) return false;
            any = true;
        }
    }
    return any;
}

}  // namespace

PdrTrack runPdr(const SensorEventLog& log, const PdrConfig& config) {
    PdrTrack track;
    track.usedSensorClock = allInertialOnSensorClock(log);
    const auto seconds = [&](const SensorTime& t) {
        return track.usedSensorClock ? static_cast<double>(*t.sensorNs) * 1e-9 : static_cast<double>(t.tMs) * 1e-3;
    };

    StepDetector detector(config.steps);
    StepLengthEstimator lengths(config.stepLength);
    TurnDetector turns(config.orientation);
    RotationHeading rotation;
    PdrPoint current;
    bool started = false;

    for (const SensorEvent& event : log.events) {
        if (const auto* acc = std::get_if<AccelerometerEvent>(&event)) {
            if (!started) {
                current.tMs = acc->time.tMs;
                track.points.push_back(current);
                started = true;
            }
            const double t = seconds(acc->time);
            turns.pushAccelerometer(t, acc->value);
            detector.pushAccelerometer(t, acc->value, [&](const StepEvent& step) {
                if (step.strength < config.minStepStrength) {
                    ++track.weakStepCandidates;
                    return;
                }
                const StepLength length = lengths.onStep(step);
                const double turn = turns.takeHeadingChange();
                // East is the track's +x axis, so north lies at +90°.
                const std::optional<double> azimuth =
                    rotation.take(static_cast<double>(acc->time.tMs) * 1e-3, config.rotationVectorMaxAgeS);
                if (config.useRotationVector && azimuth) {
                    current.headingRad = planHeadingOfAzimuth(*azimuth, std::numbers::pi / 2.0);
                    ++track.rotationVectorSteps;
                } else {
                    current.headingRad += turn;
                }
                current.x += length.meanM * portable::cos(current.headingRad);
                current.y += length.meanM * portable::sin(current.headingRad);
                current.distanceM += length.meanM;
                current.tMs = acc->time.tMs;
                track.points.push_back(current);
                ++track.stepCount;
            });
        } else if (const auto* gyro = std::get_if<GyroscopeEvent>(&event)) {
            turns.pushGyroscope(seconds(gyro->time), gyro->value);
        } else if (const auto* rot = std::get_if<RotationVectorEvent>(&event)) {
            // On the log clock: the rotation vector's own timestamps need not share the others'.
            if (config.useRotationVector) rotation.push(static_cast<double>(rot->time.tMs) * 1e-3, rot->value);
        }
    }
    track.pathLengthM = current.distanceM;
    track.accelerometer = detector.resamplerCounts();
    return track;
}

PdrPoint pdrPositionAt(const PdrTrack& track, std::int64_t tMs) noexcept {
    if (track.points.empty()) return PdrPoint{tMs, 0.0, 0.0, 0.0, 0.0};
    const auto after = std::upper_bound(track.points.begin(), track.points.end(), tMs,
                                        [](std::int64_t t, const PdrPoint& p) { return t < p.tMs; });
    if (after == track.points.begin()) return track.points.front();
    if (after == track.points.end()) return track.points.back();
    const PdrPoint& a = *(after - 1);
    const PdrPoint& b = *after;
    const double f = b.tMs == a.tMs ? 1.0 : static_cast<double>(tMs - a.tMs) / static_cast<double>(b.tMs - a.tMs);
    PdrPoint p = b;
    p.tMs = tMs;
    p.x = a.x + (b.x - a.x) * f;
    p.y = a.y + (b.y - a.y) * f;
    p.distanceM = a.distanceM + (b.distanceM - a.distanceM) * f;
    p.headingRad = b.headingRad;
    return p;
}

}  // namespace libfloor::rt
