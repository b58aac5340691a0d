// SPDX-License-Identifier: Apache-2.0
#pragma once

// Pedestrian dead reckoning alone, the prediction half of the localizer without a map: every
// detected step moves the walker by its step length along the heading, which the turn detector
// changes by the tilt-compensated gyroscope turn cumulated since the previous step, or which the
// rotation vector gives (x east, y north) where the log has one. The start is (0, 0) with heading
// 0 (the +x axis) or the rotation vector's; evaluatePdr() aligns the track with ground truth.

#include <libfloor_rt/sensors/sensor_events.hpp>
#include <libfloor_rt/sensors/orientation_filter.hpp>
#include <libfloor_rt/sensors/step_detector.hpp>
#include <libfloor_rt/sensors/step_length.hpp>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace libfloor::rt {

struct PdrConfig {
    StepDetectorConfig steps;
    StepLengthConfig stepLength;
    OrientationFilterConfig orientation;
    double minStepStrength = 0.5;  // weaker step candidates do not move the walker
    // The heading of a step from the rotation vector (sensors/rotation_heading.hpp) where the log
    // has one: absolute, so it does not drift; else the gyroscope's turns from heading 0.
    bool useRotationVector = true;
    double rotationVectorMaxAgeS = 0.5;
};

struct PdrPoint {
    std::int64_t tMs = 0;
    double x = 0.0;
    double y = 0.0;
    double headingRad = 0.0;
    double distanceM = 0.0;  // walked since the start
};

struct PdrTrack {
    std::vector<PdrPoint> points;  // the start, then one per counted step
    std::size_t stepCount = 0;
    std::size_t weakStepCandidates = 0;  // below minStepStrength
    std::size_t rotationVectorSteps = 0; // steps whose heading came from the rotation vector
    double pathLengthM = 0.0;
    bool usedSensorClock = false;  // inertial data integrated on the sensors' own clock
    ResamplerCounts accelerometer;
};

PdrTrack runPdr(const SensorEventLog& log, const PdrConfig& config = {});

// The track's position at time tMs, interpolated linearly between steps (clamped at the ends).
PdrPoint pdrPositionAt(const PdrTrack& track, std::int64_t tMs) noexcept;

}  // namespace libfloor::rt
