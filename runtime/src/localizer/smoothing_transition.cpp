// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/localizer/smoothing_transition.hpp>

#include <libfloor_rt/portable_math.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace libfloor::rt {

namespace {

constexpr double kMinusInfinity = -std::numeric_limits<double>::infinity();
constexpr double kHalfLogTwoPi = 0.91893853320467274;
// Stacked walkable triangles are at least a headroom apart; the same surface reached along two
// ways differs by rounding only.
constexpr double kSameSurfaceM = 0.5;

// log of the normalizer of N(·; 0, σ).
double gaussianLogNorm(double sigma) noexcept { return -portable::log(sigma) - kHalfLogTwoPi; }

// log N(r; 0, σ) with the normalizer given, cut off beyond kTransitionCutoffSigma.
double cutGaussianLog(double r, double sigma, double logNorm) noexcept {
    const double z = r / sigma;
    if (!(std::abs(z) <= kTransitionCutoffSigma)) return kMinusInfinity;
    return logNorm - 0.5 * z * z;
}

// log(a · e^la + b · e^lb) for weights a, b ≥ 0.
double logMixture(double a, double la, double b, double lb) noexcept {
    const double top = std::max(la, lb);
    if (top == kMinusInfinity) return kMinusInfinity;
    return top + portable::log(a * portable::exp(la - top) + b * portable::exp(lb - top));
}

// The straight line from `from` to `to` stays on the mesh and arrives on to's surface.
bool reachable(const SmoothingParticle& from, const SmoothingParticle& to, const NavMeshLocator& locator) noexcept {
    if (from.cell == to.cell) return true;  // a triangle is convex
    const MoveResult move = locator.moveOnMesh({from.x, from.y, from.z}, from.cell, to.x, to.y);
    return move.outcome == MoveOutcome::Reached && std::abs(move.location.position.z - to.z) <= kSameSurfaceM;
}

double positiveOr(double sigma, double fallback) noexcept { return sigma > 0.0 ? sigma : fallback; }

// An angle brought into [−π, π): headings are in [−π, π) and the turn is wrapped once per update,
// so two corrections suffice in all but degenerate cases (this runs for every pair).
double headingDifference(double a) noexcept {
    constexpr double kPi = 3.141592653589793, kTwoPi = 2.0 * kPi;
    if (!(std::abs(a) < 3.0 * kPi)) return wrapHeading(a);
    if (a >= kPi) a -= kTwoPi;
    if (a >= kPi) a -= kTwoPi;
    if (a < -kPi) a += kTwoPi;
    if (a < -kPi) a += kTwoPi;
    return a;
}

}  // namespace

MeshTransitionContext::MeshTransitionContext(const LocalizerMap& map_, const NavMeshLocator& locator_)
    : map(map_), locator(locator_), elevators(buildElevatorIndex(map_.mesh)) {
    cabinArea.assign(elevators.stops.size(), 0.0);
    for (std::size_t s = 0; s < elevators.stops.size() && s < map.mesh.elevatorStops.size(); ++s) {
        const NavElevatorStop& stop = map.mesh.elevatorStops[s];
        for (std::uint32_t k = 0; k < stop.cabinCount; ++k) {
            const std::size_t at = static_cast<std::size_t>(stop.firstCabin) + k;
            if (at >= map.mesh.cabinTriangles.size()) break;
            const std::uint32_t t = map.mesh.cabinTriangles[at];
            if (t < map.mesh.triangles.size()) cabinArea[s] += map.mesh.triangles[t].area;
        }
    }
}

MeshTransitionDensity::MeshTransitionDensity(const LocalizerConfig& config, const SmoothingControl& control,
                                             const MeshTransitionContext& context)
    : m_config(config), m_control(control), m_context(context) {
    // σ = 0 in a config would make the density a point mass; a micrometre keeps it finite.
    constexpr double kTiny = 1e-6;
    m_control.turnSigmaRad = positiveOr(control.turnSigmaRad, kTiny);
    m_control.motion.headingChange = wrapHeading(control.motion.headingChange);
    const double retrySigma = positiveOr(config.retryTurnSigmaRad, kTiny), restSigma = positiveOr(config.restSigmaM, kTiny);
    m_turnLogNorm = gaussianLogNorm(m_control.turnSigmaRad);
    m_retrySigma = retrySigma;
    m_retryLogNorm = gaussianLogNorm(retrySigma);
    m_restLogNorm = 2.0 * gaussianLogNorm(restSigma);
    m_headingCut = kTransitionCutoffSigma * m_control.turnSigmaRad;
    m_retriedHeadingCut = kTransitionCutoffSigma * std::max(m_control.turnSigmaRad, retrySigma);
    m_rides = control.climb.has_value() && !context.elevators.stops.empty();
    const bool mayRest = config.probabilisticSteps && control.motion.step && control.motion.strength < 1.0;
    for (int g = 0; g < kNavSurfaceClassCount; ++g) {
        const auto ground = static_cast<NavSurfaceClass>(g);
        Move& m = m_moves[g];
        stepLengthFor(control.motion, ground, config, m.mean, m.sigma);
        m.sigma = positiveOr(m.sigma, kTiny);
        m.logNorm = 2.0 * gaussianLogNorm(m.sigma);
        m.retried = config.blockedRetries > 0 && (ground == NavSurfaceClass::Stair || ground == NavSurfaceClass::Landing);
        double reach = std::abs(m.mean) + kTransitionCutoffSigma * m.sigma, across = kTransitionCutoffSigma * m.sigma;
        if (mayRest) {
            MotionInput rest = control.motion;
            rest.step = false;
            double restMean = 0.0;
            stepLengthFor(rest, ground, config, restMean, m.restSigma);
            m.restSigma = positiveOr(m.restSigma, kTiny);
            m.restLogNorm = 2.0 * gaussianLogNorm(m.restSigma);
            m.restShare = 1.0 - std::clamp(control.motion.strength, 0.0, 1.0);
            reach = std::max(reach, kTransitionCutoffSigma * m.restSigma);
            across = std::max(across, kTransitionCutoffSigma * m.restSigma);
        }
        m.reachSquared = reach * reach + across * across;
    }
}


double MeshTransitionDensity::headingLogDensity(double change, bool retried) const noexcept {
    const double first = cutGaussianLog(change, m_control.turnSigmaRad, m_turnLogNorm);
    if (!retried) return first;
    // Which of the two draws a reached move used is not known: an even mixture.
    return logMixture(0.5, first, 0.5, cutGaussianLog(change, m_retrySigma, m_retryLogNorm));
}

double MeshTransitionDensity::moveLogDensity(const Move& move, double dx, double dy, double cosHeading, double sinHeading) const noexcept {
    const double along = dx * cosHeading + dy * sinHeading;
    const double across = -dx * sinHeading + dy * cosHeading;
    const auto straight = [&](double mean, double sigma, double logNorm) {
        const double za = (along - mean) / sigma, zc = across / sigma;
        if (!(std::abs(za) <= kTransitionCutoffSigma) || !(std::abs(zc) <= kTransitionCutoffSigma)) return kMinusInfinity;
        return logNorm - 0.5 * (za * za + zc * zc);
    };
    const double step = straight(move.mean, move.sigma, move.logNorm);
    if (move.restShare <= 0.0) return step;
    return logMixture(1.0 - move.restShare, step, move.restShare, straight(0.0, move.restSigma, move.restLogNorm));
}

MeshTransitionDensity::Towards MeshTransitionDensity::towards(const SmoothingParticle& to) const noexcept {
    Towards t;
    t.m_density = this;
    t.m_to = &to;
    t.m_cosHeading = portable::cos(static_cast<double>(to.heading));
    t.m_sinHeading = portable::sin(static_cast<double>(to.heading));
    return t;
}

double MeshTransitionDensity::logDensity(const SmoothingParticle& from, const SmoothingParticle& to, double cosHeading,
                                         double sinHeading) const noexcept {
    const NavMeshView& mesh = m_context.map.mesh;
    if (from.cell >= mesh.triangles.size() || to.cell >= mesh.triangles.size()) return kMinusInfinity;
    const double dx = static_cast<double>(to.x) - from.x, dy = static_cast<double>(to.y) - from.y;

    if (m_control.allBlocked) {  // nobody moved: the resting kernel around the earlier particle
        const double rest = positiveOr(m_config.restSigmaM, 1e-6), cut = kTransitionCutoffSigma * rest;
        if (std::abs(dx) > cut || std::abs(dy) > cut) return kMinusInfinity;
        const double lh = cutGaussianLog(headingDifference(static_cast<double>(to.heading) - from.heading), m_control.turnSigmaRad, m_turnLogNorm);
        if (lh == kMinusInfinity || !reachable(from, to, m_context.locator)) return kMinusInfinity;
        return lh + m_restLogNorm - 0.5 * (dx * dx + dy * dy) / (rest * rest);
    }

    Move move = m_moves[from.ground < kNavSurfaceClassCount ? from.ground : 0];
    if (m_control.motion.step && from.ground != static_cast<std::uint8_t>(NavSurfaceClass::Stair) && from.stepScale != 1.0f) {
        // The earlier particle's gait (motion_models.cpp: level steps are scaled, treads are not).
        move.mean *= static_cast<double>(from.stepScale);
        const double reach = std::abs(move.mean) + kTransitionCutoffSigma * move.sigma, across = kTransitionCutoffSigma * move.sigma;
        move.reachSquared = std::max(move.reachSquared, reach * reach + across * across);
    }
    // The heading turns by the gyroscope from the earlier one, or is the rotation vector's
    // direction plus the earlier particle's bias.
    const double expected = m_control.motion.absoluteHeading ? *m_control.motion.absoluteHeading + from.headingBias
                                                             : static_cast<double>(from.heading) + m_control.motion.headingChange;
    const double change = headingDifference(static_cast<double>(to.heading) - expected);
    if (std::abs(change) > (move.retried ? m_retriedHeadingCut : m_headingCut)) return kMinusInfinity;

    // A cabin particle the barometer sends to another stop rides there, uniformly over its cabin.
    if (m_rides && from.ground == static_cast<std::uint8_t>(NavSurfaceClass::Elevator)) {
        const std::int32_t target = elevatorStopToRideTo(from.cell, static_cast<double>(from.zAnchor) + *m_control.climb,
                                                         m_config.elevatorMarginM, m_context.elevators);
        if (target >= 0 && m_context.cabinArea[static_cast<std::size_t>(target)] > 0.0) {
            if (m_context.elevators.stopOfTriangle[to.cell] != target) return kMinusInfinity;
            const double lh = headingLogDensity(change, move.retried);
            return lh - portable::log(m_context.cabinArea[static_cast<std::size_t>(target)]);
        }
    }

    if (dx * dx + dy * dy > move.reachSquared) return kMinusInfinity;
    const double lh = headingLogDensity(change, move.retried);
    if (lh == kMinusInfinity) return kMinusInfinity;
    const double lp = moveLogDensity(move, dx, dy, cosHeading, sinHeading);
    if (lp == kMinusInfinity || !reachable(from, to, m_context.locator)) return kMinusInfinity;
    return lh + lp;
}

}  // namespace libfloor::rt
