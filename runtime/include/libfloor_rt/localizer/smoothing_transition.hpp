// SPDX-License-Identifier: Apache-2.0
#pragma once

// The transition density of the mesh motion model (motion_models.hpp), for the off-line
// smoother's backward pass: how likely a particle recorded after update t + 1 is to have come
// from one recorded after update t, given what update t + 1's prediction used. The filter only
// samples this model; the smoother must evaluate it for any pair, so it approximates it:
//
//  - heading: h' = h + turn + N(0, σ_turn), σ_turn as the update used it (raised after a
//    deadlock); on stairs and landings with blocked retries, an even mixture with the retry's
//    wider spread (which of the two a reached move used is not known);
//  - position: the filter moves straight along h' by d ~ N(µ, σ) of the ground the particle
//    stood on (stepLengthFor: level, stair, or resting µ = 0, σ = 5 cm), with nothing across.
//    That is a line, which a different earlier particle almost never lies on, so the density
//    takes the same σ across the new heading as along it (the step's error isotropic);
//    probabilistic steps mix in the resting move with weight 1 − strength;
//  - the map: the straight line must stay on the mesh (NavMeshLocator::moveOnMesh, as the
//    filter checks it) and reach the later particle's surface, so moves go through no wall and
//    change floors only where the mesh connects them (stairs);
//  - elevators: an earlier particle in a cabin whose barometric height (its anchor + the update's
//    climb) makes the filter ride moves uniformly over the target stop's cabin (the heading still
//    turns); otherwise it walks;
//  - an update in which every move was impossible left every particle in place: the resting
//    kernel around the earlier particle, heading unchanged.
//
// Every Gaussian factor is cut off at kTransitionCutoffSigma (density taken as 0 beyond), so
// that "no earlier particle explains this one" is exact and most pairs are rejected by a few
// subtractions before any trigonometry or mesh walk. MeshTransitionDensity computes what
// depends on the config and the control once per update; the backward pass calls it for
// millions of pairs.

#include <libfloor_rt/localizer/localizer_config.hpp>
#include <libfloor_rt/localizer/localizer_map.hpp>
#include <libfloor_rt/localizer/motion_models.hpp>
#include <libfloor_rt/nav_mesh_locator.hpp>
#include <libfloor_rt/nav_surface_class.hpp>

#include <cstdint>
#include <optional>
#include <vector>

namespace libfloor::rt {

inline constexpr double kTransitionCutoffSigma = 4.0;

// One particle as the off-line smoother records it (40 bytes; floats are ample within a building).
struct SmoothingParticle {
    float x = 0.0f;
    float y = 0.0f;
    float z = 0.0f;
    float heading = 0.0f;
    float zAnchor = 0.0f;      // z when the barometer reference was last set (elevator rides)
    float headingBias = 0.0f;  // Particle::headingBias: the rotation vector's error this hypothesis carries
    float stepScale = 1.0f;    // Particle::stepScale
    float weight = 0.0f;       // the filter's weight after the update's observations
    std::uint32_t cell = 0;    // mesh triangle
    std::uint16_t floor = 0;
    std::uint8_t ground = 0;   // NavSurfaceClass of the triangle, so pairs need no look-up in the mesh
    std::uint8_t reserved = 0;
};
static_assert(sizeof(SmoothingParticle) == 40);

// What one update's prediction used, recorded with it.
struct SmoothingControl {
    MotionInput motion;
    // The σ of the heading noise in this update (raised after a deadlock); with the rotation
    // vector, that of the heading around it and the bias's wander together.
    double turnSigmaRad = 0.0;
    std::optional<double> climb;   // barometric climb since the reference, when the barometer was used
    bool allBlocked = false;       // every move was impossible: the particles stayed where they were
    bool lost = false;             // the filter's lost-track flag, passed on to the smoothed estimate
};

// The map as the density reads it, built once per smoothing.
struct MeshTransitionContext {
    MeshTransitionContext(const LocalizerMap& map, const NavMeshLocator& locator);
    const LocalizerMap& map;
    const NavMeshLocator& locator;
    ElevatorIndex elevators;
    std::vector<double> cabinArea;  // per elevator stop, m²
};

// log f(to | from) under `control` (of the update `to` was recorded after) and `config` (the
// filter's own); −infinity where the motion model cannot make the move.
class MeshTransitionDensity {
public:
    // `config` and `context` must outlive the density.
    MeshTransitionDensity(const LocalizerConfig& config, const SmoothingControl& control, const MeshTransitionContext& context);
    double logDensity(const SmoothingParticle& from, const SmoothingParticle& to) const noexcept { return towards(to)(from); }

    // The density towards one later particle as a function of the earlier one, with what
    // depends on the later particle alone computed once.
    class Towards {
    public:
        double operator()(const SmoothingParticle& from) const noexcept {
            return m_density->logDensity(from, *m_to, m_cosHeading, m_sinHeading);
        }

    private:
        friend class MeshTransitionDensity;
        const MeshTransitionDensity* m_density = nullptr;
        const SmoothingParticle* m_to = nullptr;
        double m_cosHeading = 1.0, m_sinHeading = 0.0;
    };
    // `to` must outlive the result.
    Towards towards(const SmoothingParticle& to) const noexcept;

private:
    struct Move {  // the straight move of one ground class: N(mean, sigma) along, N(0, sigma) across
        double mean = 0.0, sigma = 1.0, logNorm = 0.0, reachSquared = 0.0;
        double restSigma = 1.0, restLogNorm = 0.0, restShare = 0.0;  // probabilistic steps: the resting mixture part
        bool retried = false;  // stairs and landings: blocked moves are tried again with a wider heading
    };
    double moveLogDensity(const Move& move, double dx, double dy, double cosHeading, double sinHeading) const noexcept;
    double headingLogDensity(double change, bool retried) const noexcept;
    double logDensity(const SmoothingParticle& from, const SmoothingParticle& to, double cosHeading, double sinHeading) const noexcept;

    const LocalizerConfig& m_config;
    SmoothingControl m_control;
    const MeshTransitionContext& m_context;
    Move m_moves[kNavSurfaceClassCount];
    double m_retrySigma = 1.0;
    double m_turnLogNorm = 0.0, m_retryLogNorm = 0.0, m_restLogNorm = 0.0;
    double m_headingCut = 0.0, m_retriedHeadingCut = 0.0;
    bool m_rides = false;
};

inline double meshTransitionLogDensity(const SmoothingParticle& from, const SmoothingParticle& to, const SmoothingControl& control,
                                       const LocalizerConfig& config, const MeshTransitionContext& context) noexcept {
    return MeshTransitionDensity(config, control, context).logDensity(from, to);
}

}  // namespace libfloor::rt
