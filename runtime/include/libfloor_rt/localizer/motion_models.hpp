// SPDX-License-Identifier: Apache-2.0
#pragma once

// The filter's transitions (thesis 4.4 and Chapter 3), one particle at a time:
//  - predictOnMesh: (3.37) heading update by the gyroscope turn plus noise (or, ours, the
//    rotation vector's walking direction plus the particle's slowly wandering bias), then (3.35)
//    a straight move by the step length (per ground type: tread on stairs; on level ground
//    scaled by the particle's gait) along the new heading,
//    checked against the mesh: a target that is off the mesh or behind a wall is unreachable
//    and the particle stays where it was (the caller gives it weight 0, L12676). Stairs change
//    the height because the move crosses onto the stair's triangles.
//  - predictOnGrid: Algorithm 1, a random walk along grid edges until the walked length
//    reaches the step length, with the distance and heading errors carried in the particle and
//    edge choice by (3.25) heading × (3.33) importance; stair edges count 2.5 times (L5903).
//  - rideElevator: a particle standing in an elevator cabin moves to the stop whose height the
//    barometer says it is at (elevators have no slope the mesh could walk).

#include <libfloor_rt/localizer/localizer_config.hpp>
#include <libfloor_rt/localizer/localizer_map.hpp>
#include <libfloor_rt/localizer/particle.hpp>
#include <libfloor_rt/localizer/random_stream.hpp>
#include <libfloor_rt/nav_mesh_locator.hpp>

#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

namespace libfloor::rt {

// An angle brought into [−π, π) without the atan2 of wrapAngle (this runs per particle).
inline double wrapHeading(double a) noexcept {
    constexpr double kTwoPi = 6.283185307179586;
    return a - kTwoPi * std::floor((a + 3.141592653589793) / kTwoPi);
}

struct MotionInput {
    bool step = false;           // a detected step; false: a forced update (µ = 0, L12681)
    double strength = 1.0;       // the step's probability (2.30)
    double headingChange = 0.0;  // gyroscope turn since the previous update, radians
    // The walking direction from the rotation vector (plan radians), when the phone gives one:
    // then the heading is this plus the particle's bias, and headingChange is not used.
    std::optional<double> absoluteHeading;
};

// A new hypothesis's sensor errors (Particle::headingBias, stepScale), drawn from their priors.
void drawSensorErrors(Particle& particle, const LocalizerConfig& config, RandomStream& random) noexcept;

// The step length a particle on `ground` draws (mean and σ) for this update.
void stepLengthFor(const MotionInput& input, NavSurfaceClass ground, const LocalizerConfig& config, double& mean,
                   double& sigma) noexcept;

// true: moved (or stayed legitimately); false: the move was impossible, the particle is unchanged.
bool predictOnMesh(Particle& particle, const MotionInput& input, const LocalizerConfig& config,
                   const NavMeshLocator& locator, const LocalizerMap& map, RandomStream& random) noexcept;

// The draws predictOnMesh starts with, in its order: whether the particle takes the step
// (probabilistic steps), then the normals of the gait's walk, the step length, the heading bias's
// walk (with an absolute heading) and the heading noise. Only the retries of a blocked move on
// stairs draw more, afterwards. Drawn for a block of particles first and moved after, the
// elementary functions of neighbouring particles overlap in the processor instead of one
// waiting for the other; the same draws from the same stream, so the same particles.
struct MeshMoveDraws {
    bool step = false;
    double stepScaleWalk = 0.0;    // drawn when step and stepScaleWalk > 0
    double stepLength = 0.0;
    double headingBiasWalk = 0.0;  // drawn with an absolute heading
    double heading = 0.0;
};
MeshMoveDraws drawMeshMove(const MotionInput& input, const LocalizerConfig& config, RandomStream& random) noexcept;
// predictOnMesh on draws drawMeshMove took from `random`, which then continues the stream.
bool predictOnMesh(Particle& particle, const MotionInput& input, const LocalizerConfig& config, const NavMeshLocator& locator,
                   const LocalizerMap& map, const MeshMoveDraws& draws, RandomStream& random) noexcept;

bool predictOnGrid(Particle& particle, const MotionInput& input, const LocalizerConfig& config, const LocalizerMap& map,
                   RandomStream& random) noexcept;

// Which cabin triangles belong to which stop, built once per mesh.
struct ElevatorIndex {
    struct Stop {
        std::uint32_t element = 0;
        std::uint16_t floor = 0;
        double z = 0.0;                 // mean height of its cabin triangles
        std::uint32_t firstStop = 0;    // the elevator's stops are [firstStop, firstStop + stopCount)
        std::uint32_t stopCount = 0;
    };
    std::vector<Stop> stops;                // same order as NavMeshView::elevatorStops
    std::vector<std::int32_t> stopOfTriangle;  // per triangle, −1 when not a cabin triangle
};
ElevatorIndex buildElevatorIndex(const NavMeshView& mesh);

// The stop (index into ElevatorIndex::stops) a particle on `triangle` rides to: that of its
// elevator nearest in height to `expectedZ`, when it fits at least `margin` metres better than
// the current one; −1 when it stays (or is not in a cabin). The off-line smoother reads it too.
std::int32_t elevatorStopToRideTo(std::uint32_t triangle, double expectedZ, double margin, const ElevatorIndex& elevators) noexcept;

// Moves a cabin particle to the stop elevatorStopToRideTo names, uniformly over its cabin.
// Returns true when it moved.
bool rideElevator(Particle& particle, double expectedZ, double margin, const ElevatorIndex& elevators,
                  const LocalizerMap& map, RandomStream& random) noexcept;

}  // namespace libfloor::rt
