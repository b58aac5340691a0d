// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/localizer/smoothing_transition.hpp>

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

// log N(r; 0, σ), cut off beyond kTransitionCutoffSigma.
double cutGaussianLog(double r, double sigma) noexcept {
    if (!(sigma > 0.0)) return r == 0.0 ? 0.0 : kMinusInfinity;
    const double z = r / sigma;
    if (!(std::abs(z) <= kTransitionCutoffSigma)) return kMinusInfinity;
    return -0.5 * z * z - std::log(sigma) - kHalfLogTwoPi;
}

// log(a · e^la + b · e^lb) for weights a, b ≥ 0.
double logMixture(double a, double la, double b, double lb) noexcept {
    const double top = std::max(la, lb);
    if (top == kMinusInfinity) return kMinusInfinity;
    return top + std::log(a * std::exp(la - top) + b * std::exp(lb - top));
}

double headingLogDensity(double change, double sigma, bool retried, double retrySigma) noexcept {
    if (!retried) return cutGaussianLog(change, sigma);
    return logMixture(0.5, cutGaussianLog(change, sigma), 0.5, cutGaussianLog(change, retrySigma));
}

// The straight line from `from` to `to` stays on the mesh and arrives on to's surface.
bool reachable(const SmoothingParticle& from, const SmoothingParticle& to, const NavMeshLocator& locator) noexcept {
    if (from.cell == to.cell) return true;  // a triangle is convex
    const MoveResult move = locator.moveOnMesh({from.x, from.y, from.z}, from.cell, to.x, to.y);
    return move.outcome == MoveOutcome::Reached && std::abs(move.location.position.z - to.z) <= kSameSurfaceM;
}

// Both position factors of a straight move of N(mean, sigma) along `heading`, the same σ across.
double moveLogDensity(double dx, double dy, double cosHeading, double sinHeading, double mean, double sigma) noexcept {
    const double along = dx * cosHeading + dy * sinHeading;
    const double across = -dx * sinHeading + dy * cosHeading;
    const double la = cutGaussianLog(along - mean, sigma);
    if (la == kMinusInfinity) return kMinusInfinity;
    return la + cutGaussianLog(across, sigma);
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

double meshTransitionLogDensity(const SmoothingParticle& from, const SmoothingParticle& to, const SmoothingControl& control,
                                const LocalizerConfig& config, const MeshTransitionContext& context) noexcept {
    const NavMeshView& mesh = context.map.mesh;
    if (from.cell >= mesh.triangles.size() || to.cell >= mesh.triangles.size()) return kMinusInfinity;
    const double dx = static_cast<double>(to.x) - from.x, dy = static_cast<double>(to.y) - from.y;

    if (control.allBlocked) {  // nobody moved: the resting kernel around the earlier particle
        const double lh = cutGaussianLog(wrapHeading(static_cast<double>(to.heading) - from.heading), control.turnSigmaRad);
        if (lh == kMinusInfinity) return kMinusInfinity;
        const double lp = cutGaussianLog(dx, config.restSigmaM) + cutGaussianLog(dy, config.restSigmaM);
        if (lp == kMinusInfinity || !reachable(from, to, context.locator)) return kMinusInfinity;
        return lh + lp;
    }

    const auto ground = static_cast<NavSurfaceClass>(mesh.triangles[from.cell].surfaceClass);
    const bool retried = config.blockedRetries > 0 && (ground == NavSurfaceClass::Stair || ground == NavSurfaceClass::Landing);
    const double change = wrapHeading(static_cast<double>(to.heading) - from.heading - control.motion.headingChange);
    const double lh = headingLogDensity(change, control.turnSigmaRad, retried, config.retryTurnSigmaRad);
    if (lh == kMinusInfinity) return kMinusInfinity;

    if (control.climb && !context.elevators.stops.empty()) {
        const std::int32_t target =
            elevatorStopToRideTo(from.cell, static_cast<double>(from.zAnchor) + *control.climb, config.elevatorMarginM, context.elevators);
        if (target >= 0 && context.cabinArea[static_cast<std::size_t>(target)] > 0.0) {
            if (context.elevators.stopOfTriangle[to.cell] != target) return kMinusInfinity;
            return lh - std::log(context.cabinArea[static_cast<std::size_t>(target)]);
        }
    }

    double mean = 0.0, sigma = 0.0;
    stepLengthFor(control.motion, ground, config, mean, sigma);
    const bool mayRest = config.probabilisticSteps && control.motion.step && control.motion.strength < 1.0;
    double restMean = 0.0, restSigma = 0.0;
    if (mayRest) {
        MotionInput rest = control.motion;
        rest.step = false;
        stepLengthFor(rest, ground, config, restMean, restSigma);
    }
    // Farther than any factor reaches: no trigonometry needed.
    const double reach = std::max(std::abs(mean) + kTransitionCutoffSigma * sigma,
                                  mayRest ? std::abs(restMean) + kTransitionCutoffSigma * restSigma : 0.0);
    const double across = kTransitionCutoffSigma * std::max(sigma, mayRest ? restSigma : 0.0);
    if (dx * dx + dy * dy > reach * reach + across * across) return kMinusInfinity;

    const double c = std::cos(static_cast<double>(to.heading)), s = std::sin(static_cast<double>(to.heading));
    double lp = moveLogDensity(dx, dy, c, s, mean, sigma);
    if (mayRest) {
        const double strength = std::clamp(control.motion.strength, 0.0, 1.0);
        lp = logMixture(strength, lp, 1.0 - strength, moveLogDensity(dx, dy, c, s, restMean, restSigma));
    }
    if (lp == kMinusInfinity || !reachable(from, to, context.locator)) return kMinusInfinity;
    return lh + lp;
}

}  // namespace libfloor::rt
