// SPDX-License-Identifier: Apache-2.0
#pragma once

// The walk plan in time: the walker's position, heading and gait at every instant, and the
// list of the steps they really took (the truth the step detector is scored against).
//  - Level floor: steps of stepLengthM at cadenceHz (thesis: ≈1.8 Hz, ≈70 cm), both with a small
//    per-step jitter; position advances linearly in time within each step.
//  - Stairs: one step per tread (tread depth ≈30 cm, thesis L10947) at the measured stair rates
//    of thesis table 6.9 (1.85 treads/s up, 2.09 down).
//  - Corners: the heading blends linearly over ±cornerRadiusM of path around each corner, so
//    the gyroscope sees a finite turn rate; a walk that starts facing elsewhere begins with a
//    turn on the spot.
//  - Elevators: waiting at the door, a jerk-limited ride (the acceleration rises and falls as
//    sin², 0.8 m/s² peak, 1 m/s), the doors again.
//  - Sensor faults a real walk has: an occasional step too soft for any detector (still a true
//    step) and occasional jolts while standing (not a step, but they look like one); the first
//    and the last step of every stretch of walking are gentler (starting and stopping).

#include <libfloor_rt/simulation/sim_random.hpp>
#include <libfloor_rt/simulation/walk_plan.hpp>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace libfloor::rt {

struct WalkerOptions {
    double stepLengthM = 0.70;
    double cadenceHz = 1.8;
    double stepJitter = 0.04;  // relative σ of each step's length and duration
    double stairTreadM = 0.30;
    double stairUpTreadsPerS = 1.85;
    double stairDownTreadsPerS = 2.09;
    double cornerRadiusM = 0.5;
    double turnOnSpotRateRadS = 1.6;  // ≈90 °/s
    double standAtStartS = 6.0;       // lets the barometer's start-up artefact pass (thesis L11095)
    double standAtEndS = 3.0;
    double elevatorWaitMinS = 5.0;
    double elevatorWaitMaxS = 20.0;
    double elevatorDoorS = 3.0;
    double elevatorSpeedMps = 1.0;
    double elevatorAccelMps2 = 0.8;
    double softStepProbability = 0.005;  // per step
    double joltsPerMinute = 0.5;         // while standing
};

enum class SimMotion : std::uint8_t { Standing, Walking, Stairs, Turning, Elevator };

struct TrueStep {
    double tS = 0.0;         // start of the step
    double durationS = 0.0;
    double lengthM = 0.0;    // horizontal
    bool stairs = false;
    bool soft = false;       // too soft to be detected
};

struct TrajectoryState {
    SimPoint position;       // floor: the floor of the piece being walked (stairs: where it leads)
    double headingRad = 0.0; // unwrapped, counter-clockwise from +x
    SimMotion motion = SimMotion::Standing;
    double speedMps = 0.0;   // horizontal
    double gaitPhase = -1.0; // [0, 1) inside a step or a jolt, −1 otherwise
    double gaitFrequencyHz = 0.0;
    double gaitAmplitude = 0.0;     // m/s², vertical heel-strike amplitude
    double verticalAccelMps2 = 0.0; // elevator
};

class Trajectory {
public:
    TrajectoryState at(double tS) const;
    double durationS() const noexcept { return m_duration; }
    const std::vector<TrueStep>& steps() const noexcept { return m_steps; }
    std::size_t joltCount() const noexcept { return m_jolts.size(); }
    double walkedLengthM() const noexcept { return m_walked; }

private:
    friend Trajectory buildTrajectory(const WalkPlan&, const WalkerOptions&, SimRandom&);

    struct Run {  // consecutive walking pieces
        std::vector<SimPoint> points;
        std::vector<double> distance;  // cumulative horizontal, per point
        std::vector<double> heading;   // unwrapped, per segment
        std::vector<double> radius;    // corner blend at each point (0 at the ends)
        std::vector<SimGround> ground; // per segment
        SimPoint pointAt(double s) const;
        double headingAt(double s) const;
        std::size_t segmentAt(double s) const;
    };
    enum class SpanKind : std::uint8_t { Stand, Turn, Step, Ride };
    struct Span {
        SpanKind kind = SpanKind::Stand;
        double t0 = 0.0, t1 = 0.0;
        SimPoint from, to;  // Stand/Turn: from; Ride: from → to
        double heading0 = 0.0, heading1 = 0.0;
        std::size_t run = 0;
        double s0 = 0.0, s1 = 0.0;
        double amplitude = 0.0;
        bool stairs = false;
        double rideAccelS = 0.0, rideCruiseS = 0.0, rideAccel = 0.0;  // Ride profile
    };
    struct Jolt {
        double t0 = 0.0, durationS = 0.0, amplitude = 0.0;
    };

    std::vector<Run> m_runs;
    std::vector<Span> m_spans;  // contiguous in time
    std::vector<Jolt> m_jolts;
    std::vector<TrueStep> m_steps;
    double m_duration = 0.0;
    double m_walked = 0.0;
};

Trajectory buildTrajectory(const WalkPlan& plan, const WalkerOptions& options, SimRandom& random);

}  // namespace libfloor::rt
