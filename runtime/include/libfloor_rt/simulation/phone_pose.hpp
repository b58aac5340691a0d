// SPDX-License-Identifier: Apache-2.0
#pragma once

// How the simulated walker holds the phone: in front of the body, in one of the three poses of
// the thesis's turntable tests (table 6.6): flat (screen up, top edge forward), portrait tilted
// up by 45° for viewing (top edge forward), landscape tilted by 45° (the phone's left edge, −x,
// forward). On top of the pose the hand wanders slowly (a few degrees over seconds) and the
// phone pitches a little with every step.

#include <libfloor_rt/sensors/quaternion.hpp>
#include <libfloor_rt/simulation/sim_random.hpp>
#include <libfloor_rt/simulation/trajectory.hpp>

#include <array>

namespace libfloor::rt {

enum class PhonePoseKind : std::uint8_t { Flat, Portrait, Landscape };

struct PhonePoseOptions {
    PhonePoseKind kind = PhonePoseKind::Portrait;
    double tiltDeg = 45.0;        // portrait and landscape; flat is 0
    double stepPitchDeg = 1.5;    // amplitude of the pitch with every step
    double wanderDeg = 2.0;       // amplitude of the slow hand wander (each of pitch, roll, yaw)
};

// The device axis that points where the walker goes (for the eCompass).
Vector3 forwardAxisOf(PhonePoseKind kind) noexcept;

class PhonePoseModel {
public:
    PhonePoseModel(PhonePoseOptions options, SimRandom& random);

    // Device → world rotation (world x, y as the plan, z up) for the walker's state at tS.
    Quaternion orientation(const TrajectoryState& state, double tS) const noexcept;
    const PhonePoseOptions& options() const noexcept { return m_options; }

private:
    struct Wave {
        double amplitudeRad = 0.0, angularRate = 0.0, phase = 0.0;
    };
    double wander(int axis, double tS) const noexcept;

    PhonePoseOptions m_options;
    Quaternion m_hold;        // the pose relative to the walking direction
    double m_yawOffset = 0.0; // heading → device yaw
    std::array<std::array<Wave, 3>, 3> m_waves{};  // per axis, three incommensurate waves
};

}  // namespace libfloor::rt
