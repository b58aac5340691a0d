// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/localizer/motion_models.hpp>

#include <libfloor_rt/nav_mesh_sampler.hpp>
#include <libfloor_rt/portable_math.hpp>
#include <libfloor_rt/sensors/angles.hpp>

#include <algorithm>
#include <array>
#include <cmath>

namespace libfloor::rt {

void stepLengthFor(const MotionInput& input, NavSurfaceClass ground, const LocalizerConfig& config, double& mean,
                   double& sigma) noexcept {
    if (!input.step) {
        mean = 0.0;
        sigma = config.restSigmaM;
    } else if (ground == NavSurfaceClass::Stair) {
        mean = config.stairStepM;
        sigma = config.stairStepSigmaM;
    } else {
        mean = config.stepM;
        sigma = config.stepSigmaM;
    }
}

namespace {

// The step length on the normal draw `normal`.
double stepLengthFrom(const Particle& particle, const MotionInput& input, NavSurfaceClass ground, const LocalizerConfig& config,
                      double normal) noexcept {
    double mean = 0.0, sigma = 0.0;
    stepLengthFor(input, ground, config, mean, sigma);
    if (input.step && ground != NavSurfaceClass::Stair) mean *= particle.stepScale;  // a tread is a tread
    return mean + sigma * normal;
}

double stepLengthOf(const Particle& particle, const MotionInput& input, NavSurfaceClass ground, const LocalizerConfig& config,
                    RandomStream& random) noexcept {
    return stepLengthFrom(particle, input, ground, config, random.normal());
}

}  // namespace

void drawSensorErrors(Particle& particle, const LocalizerConfig& config, RandomStream& random) noexcept {
    particle.headingBias = static_cast<float>(config.headingBiasSigmaRad * random.normal());
    particle.stepScale = static_cast<float>(
        std::clamp(1.0 + config.stepScaleSigma * random.normal(), config.stepScaleMin, config.stepScaleMax));
}

namespace {

// Where the particle's heading goes this update before noise: the rotation vector's direction
// plus its bias (which first wanders a little), or the previous heading turned by the gyroscope.
// With an absolute heading on the bias walk's normal draw `normal` (not drawn otherwise).
double headingBaseFrom(Particle& particle, const MotionInput& input, const LocalizerConfig& config, double normal) noexcept {
    if (!input.absoluteHeading) return particle.heading + input.headingChange;
    particle.headingBias = static_cast<float>(wrapHeading(particle.headingBias + config.headingBiasWalkRad * normal));
    return *input.absoluteHeading + particle.headingBias;
}

double headingBase(Particle& particle, const MotionInput& input, const LocalizerConfig& config, RandomStream& random) noexcept {
    if (!input.absoluteHeading) return headingBaseFrom(particle, input, config, 0.0);
    return headingBaseFrom(particle, input, config, random.normal());
}

double headingNoise(const MotionInput& input, const LocalizerConfig& config) noexcept {
    return input.absoluteHeading ? config.absoluteHeadingSigmaRad : config.turnSigmaRad;
}

// The gait wanders slowly too; only steps inform it.
bool walksStepScale(const MotionInput& input, const LocalizerConfig& config) noexcept {
    return input.step && !(config.stepScaleWalk <= 0.0);
}

void walkStepScaleBy(Particle& particle, const LocalizerConfig& config, double normal) noexcept {
    particle.stepScale = static_cast<float>(
        std::clamp(particle.stepScale + config.stepScaleWalk * normal, config.stepScaleMin, config.stepScaleMax));
}

void walkStepScale(Particle& particle, const MotionInput& input, const LocalizerConfig& config, RandomStream& random) noexcept {
    if (walksStepScale(input, config)) walkStepScaleBy(particle, config, random.normal());
}

// Probabilistic step detection (L9068): only a share `strength` of the particles takes the step.
MotionInput sampledInput(const MotionInput& input, const LocalizerConfig& config, RandomStream& random) noexcept {
    MotionInput sampled = input;
    if (input.step && config.probabilisticSteps && random.uniform() >= input.strength) sampled.step = false;
    return sampled;
}

}  // namespace

MeshMoveDraws drawMeshMove(const MotionInput& input, const LocalizerConfig& config, RandomStream& random) noexcept {
    // predictOnMesh's draws in its order: sampledInput, walkStepScale, stepLengthOf, headingBase,
    // the heading noise; each under the condition it is drawn under there.
    MeshMoveDraws draws;
    draws.step = sampledInput(input, config, random).step;
    MotionInput sampled = input;
    sampled.step = draws.step;
    if (walksStepScale(sampled, config)) draws.stepScaleWalk = random.normal();
    draws.stepLength = random.normal();
    if (input.absoluteHeading) draws.headingBiasWalk = random.normal();
    draws.heading = random.normal();
    return draws;
}

bool predictOnMesh(Particle& particle, const MotionInput& input, const LocalizerConfig& config,
                   const NavMeshLocator& locator, const LocalizerMap& map, RandomStream& random) noexcept {
    const MeshMoveDraws draws = drawMeshMove(input, config, random);
    return predictOnMesh(particle, input, config, locator, map, draws, random);
}

bool predictOnMesh(Particle& particle, const MotionInput& input, const LocalizerConfig& config, const NavMeshLocator& locator,
                   const LocalizerMap& map, const MeshMoveDraws& draws, RandomStream& random) noexcept {
    MotionInput in = input;
    in.step = draws.step;
    const NavTriangle& triangle = map.mesh.triangles[particle.cell];
    // walkStepScale, stepLengthOf and headingBase on the drawn normals.
    if (walksStepScale(in, config)) walkStepScaleBy(particle, config, draws.stepScaleWalk);
    const auto ground = static_cast<NavSurfaceClass>(triangle.surfaceClass);
    const double d = stepLengthFrom(particle, in, ground, config, draws.stepLength);
    const float biasBefore = particle.headingBias;
    const double base = headingBaseFrom(particle, in, config, draws.headingBiasWalk);
    double heading = wrapHeading(base + headingNoise(in, config) * draws.heading);
    for (int attempt = 0;; ++attempt) {
        double sine = 0.0, cosine = 0.0;
        portable::sincos(heading, sine, cosine);  // the same bits as cos and sin apart
        const double tx = particle.x + d * cosine;
        const double ty = particle.y + d * sine;
        const MoveResult move = locator.moveOnMesh({particle.x, particle.y, particle.z}, particle.cell, tx, ty);
        if (move.outcome == MoveOutcome::Reached) {
            particle.heading = heading;
            particle.x = move.location.position.x;
            particle.y = move.location.position.y;
            particle.z = move.location.position.z;
            particle.cell = move.location.triangle;
            for (int i = 0; i < 3; ++i) particle.barycentric[i] = static_cast<float>(move.location.barycentric[i]);
            particle.floor = floorOfHeight(map, particle.z);
            return true;
        }
        // Only on stairs: on level ground a blocked move is the evidence that sorts out wrong
        // headings (retrying everywhere doubled the median error of unknown starts).
        if (attempt >= config.blockedRetries || (ground != NavSurfaceClass::Stair && ground != NavSurfaceClass::Landing)) {
            particle.headingBias = biasBefore;  // "unchanged" (the caller may keep it)
            return false;
        }
        heading = wrapHeading(base + config.retryTurnSigmaRad * random.normal());
    }
}

bool predictOnGrid(Particle& particle, const MotionInput& input, const LocalizerConfig& config, const LocalizerMap& map,
                   RandomStream& random) noexcept {
    const NavGridView& grid = map.grid;
    const MotionInput in = sampledInput(input, config, random);
    particle.heading = wrapHeading(headingBase(particle, in, config, random) + headingNoise(in, config) * random.normal());
    walkStepScale(particle, in, config, random);
    // Stairs are slowed down edge by edge below (×2.5), so the walk length is the level one.
    const double walk = std::abs(stepLengthOf(particle, in, NavSurfaceClass::Floor, config, random));

    std::uint32_t v = particle.cell;
    double walked = particle.distanceError;
    double headingError = particle.headingError;
    std::array<std::uint32_t, kNavMaxNeighbours> candidates{};
    std::array<double, kNavMaxNeighbours> weights{};
    // Each edge is at least gs long; the bound only guards against a degenerate grid.
    for (int guard = 0; walked < walk && guard < 1000; ++guard) {
        const double requested = particle.heading + headingError;
        const NavGridVertex& from = grid.vertices[v];
        std::size_t n = 0;
        double total = 0.0;
        for (const std::uint32_t j : grid.neighboursOf(v)) {
            const NavGridVertex& to = grid.vertices[j];
            if (to.xCm == from.xCm && to.yCm == from.yCm) continue;  // elevator edge: not walked
            const double alpha = angleDifference(requested, grid.edgeHeading(v, j));
            const double w = portable::exp(-0.5 * alpha * alpha / (config.gridEdgeSigmaRad * config.gridEdgeSigmaRad)) *
                             std::max(grid.importance(j), 1e-3);
            candidates[n] = j;
            weights[n] = w;
            total += w;
            ++n;
        }
        if (n == 0 || !(total > 0.0)) return false;  // an isolated vertex: nowhere to go
        double pick = random.uniform() * total;
        std::size_t chosen = n - 1;
        for (std::size_t k = 0; k < n; ++k) {
            if (pick < weights[k]) {
                chosen = k;
                break;
            }
            pick -= weights[k];
        }
        const std::uint32_t j = candidates[chosen];
        // Requested minus taken (the sign fix of spec note 6.1), so the next edge makes up for it.
        headingError = static_cast<float>(wrapAngle(headingError + angleDifference(grid.edgeHeading(v, j), particle.heading)));
        walked += grid.edgeLength(v, j) * (grid.isStairEdge(v, j) ? 2.5 : 1.0);
        v = j;
    }
    particle.distanceError = static_cast<float>(walked - walk);
    particle.headingError = static_cast<float>(headingError);
    particle.cell = v;
    const NavPoint p = grid.position(v);
    particle.x = p.x;
    particle.y = p.y;
    particle.z = p.z;
    particle.floor = floorOfHeight(map, particle.z);
    return true;
}

ElevatorIndex buildElevatorIndex(const NavMeshView& mesh) {
    ElevatorIndex index;
    index.stopOfTriangle.assign(mesh.triangles.size(), -1);
    for (std::size_t s = 0; s < mesh.elevatorStops.size(); ++s) {
        const NavElevatorStop& stop = mesh.elevatorStops[s];
        ElevatorIndex::Stop out;
        out.element = stop.element;
        out.floor = stop.floor;
        double zSum = 0.0;
        std::size_t zCount = 0;
        for (std::uint32_t k = 0; k < stop.cabinCount; ++k) {
            const std::size_t at = static_cast<std::size_t>(stop.firstCabin) + k;
            if (at >= mesh.cabinTriangles.size()) break;
            const std::uint32_t t = mesh.cabinTriangles[at];
            if (t >= mesh.triangles.size()) continue;
            index.stopOfTriangle[t] = static_cast<std::int32_t>(s);
            for (const std::uint32_t v : mesh.triangles[t].v) {
                if (v < mesh.vertices.size()) {
                    zSum += mesh.vertices[v].z;
                    ++zCount;
                }
            }
        }
        out.z = zCount > 0 ? zSum / static_cast<double>(zCount) : 0.0;
        index.stops.push_back(out);
    }
    // Stops of one elevator are consecutive (nav_mesh.hpp).
    for (std::size_t s = 0; s < index.stops.size();) {
        std::size_t e = s;
        while (e < index.stops.size() && index.stops[e].element == index.stops[s].element) ++e;
        for (std::size_t k = s; k < e; ++k) {
            index.stops[k].firstStop = static_cast<std::uint32_t>(s);
            index.stops[k].stopCount = static_cast<std::uint32_t>(e - s);
        }
        s = e;
    }
    return index;
}

std::int32_t elevatorStopToRideTo(std::uint32_t triangle, double expectedZ, double margin, const ElevatorIndex& elevators) noexcept {
    if (triangle >= elevators.stopOfTriangle.size()) return -1;
    const std::int32_t current = elevators.stopOfTriangle[triangle];
    if (current < 0) return -1;
    const ElevatorIndex::Stop& here = elevators.stops[static_cast<std::size_t>(current)];
    std::size_t best = static_cast<std::size_t>(current);
    for (std::uint32_t k = here.firstStop; k < here.firstStop + here.stopCount; ++k)
        if (std::abs(elevators.stops[k].z - expectedZ) < std::abs(elevators.stops[best].z - expectedZ)) best = k;
    if (best == static_cast<std::size_t>(current)) return -1;
    if (std::abs(here.z - expectedZ) - std::abs(elevators.stops[best].z - expectedZ) < margin) return -1;
    return static_cast<std::int32_t>(best);
}

bool rideElevator(Particle& particle, double expectedZ, double margin, const ElevatorIndex& elevators,
                  const LocalizerMap& map, RandomStream& random) noexcept {
    const std::int32_t target = elevatorStopToRideTo(particle.cell, expectedZ, margin, elevators);
    if (target < 0) return false;
    const NavElevatorStop& stop = map.mesh.elevatorStops[static_cast<std::size_t>(target)];
    if (stop.cabinCount == 0 || static_cast<std::size_t>(stop.firstCabin) + stop.cabinCount > map.mesh.cabinTriangles.size())
        return false;
    const std::uint32_t t =
        pickTriangleByArea(map.mesh, map.mesh.cabinTriangles.subspan(stop.firstCabin, stop.cabinCount), random.uniform());
    // Two named draws: the order of a call's arguments is the compiler's choice (GCC and Clang differ).
    const double u = random.uniform();
    const double v = random.uniform();
    const NavLocation at = samplePointOnTriangle(map.mesh, t, u, v);
    particle.x = at.position.x;
    particle.y = at.position.y;
    particle.z = at.position.z;
    particle.cell = at.triangle;
    for (int i = 0; i < 3; ++i) particle.barycentric[i] = static_cast<float>(at.barycentric[i]);
    particle.floor = floorOfHeight(map, particle.z);
    return true;
}

}  // namespace libfloor::rt
