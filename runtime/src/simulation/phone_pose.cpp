// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/simulation/phone_pose.hpp>

#include <libfloor_rt/portable_math.hpp>
#include <libfloor_rt/sensors/angles.hpp>

#include <cmath>
#include <numbers>

namespace libfloor::rt {

Vector3 forwardAxisOf(PhonePoseKind kind) noexcept {
    return kind == PhonePoseKind::Landscape ? Vector3{-1.0, 0.0, 0.0} : Vector3{0.0, 1.0, 0.0};
}

PhonePoseModel::PhonePoseModel(PhonePoseOptions options, SimRandom& random) : m_options(options) {
    const double tilt = options.tiltDeg * kDegToRad;
    switch (options.kind) {
        case PhonePoseKind::Flat:
            m_yawOffset = -std::numbers::pi / 2.0;  // device +y along the heading
            break;
        case PhonePoseKind::Portrait:
            m_yawOffset = -std::numbers::pi / 2.0;
            m_hold = fromAxisAngle({1.0, 0.0, 0.0}, tilt);  // top edge up, screen towards the walker
            break;
        case PhonePoseKind::Landscape:
            m_yawOffset = std::numbers::pi;  // device −x along the heading
            m_hold = fromAxisAngle({0.0, 1.0, 0.0}, tilt);
            break;
    }
    for (auto& axis : m_waves) {
        for (Wave& w : axis) {
            w.amplitudeRad = options.wanderDeg * kDegToRad / std::sqrt(3.0) * random.uniform(0.5, 1.5);
            w.angularRate = 2.0 * std::numbers::pi / random.uniform(4.0, 20.0);
            w.phase = random.uniform(0.0, 2.0 * std::numbers::pi);
        }
    }
}

double PhonePoseModel::wander(int axis, double tS) const noexcept {
    double sum = 0.0;
    for (const Wave& w : m_waves[static_cast<std::size_t>(axis)]) sum += w.amplitudeRad * portable::sin(w.angularRate * tS + w.phase);
    return sum;
}

Quaternion PhonePoseModel::orientation(const TrajectoryState& state, double tS) const noexcept {
    const Quaternion yaw = fromAxisAngle({0.0, 0.0, 1.0}, state.headingRad + m_yawOffset + wander(2, tS));
    double pitch = wander(0, tS);
    if (state.gaitPhase >= 0.0) pitch += m_options.stepPitchDeg * kDegToRad * portable::sin(2.0 * std::numbers::pi * state.gaitPhase);
    const Quaternion hand = fromAxisAngle({1.0, 0.0, 0.0}, pitch) * fromAxisAngle({0.0, 1.0, 0.0}, wander(1, tS));
    return normalized(yaw * m_hold * hand);
}

}  // namespace libfloor::rt
