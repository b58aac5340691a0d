// SPDX-License-Identifier: GPL-3.0-or-later
// The off-line smoother's transition density (smoothing_transition.hpp) against the filter's
// motion model on the office sample: every move predictOnMesh and rideElevator make has a
// non-zero density, the density integrates to 1 where no wall is near, and moves through a wall
// or straight up to another floor have none.
#include "sample_bundles.hpp"

#include <libfloor_rt/localizer/motion_models.hpp>
#include <libfloor_rt/localizer/random_stream.hpp>
#include <libfloor_rt/localizer/smoothing_transition.hpp>
#include <libfloor_rt/nav_mesh_sampler.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <optional>
#include <vector>

namespace libfloor::rt {
namespace {

// A Gaussian factor is cut at 4σ (6.3e-5 of its mass); a move has up to three factors.
constexpr double kCoveredShare = 0.999;
// Measured 0.9998 on a 2 cm × 0.25° grid (docs/localizer.md).
constexpr double kIntegralTolerance = 0.005;

class OfficeTransition : public ::testing::Test {
protected:
    void SetUp() override {
        sample = &test::sampleBundle("office");
        ASSERT_TRUE(sample->error.empty()) << sample->error;
        locator.emplace(sample->map.mesh);
        context.emplace(sample->map, *locator);
    }
    SmoothingParticle recorded(const Particle& p) const {
        SmoothingParticle s;
        s.x = static_cast<float>(p.x);
        s.y = static_cast<float>(p.y);
        s.z = static_cast<float>(p.z);
        s.heading = static_cast<float>(p.heading);
        s.zAnchor = static_cast<float>(p.zAnchor);
        s.weight = 1.0f;
        s.cell = p.cell;
        s.floor = p.floor;
        s.ground = sample->map.mesh.triangles[p.cell].surfaceClass;
        return s;
    }
    Particle onMesh(const NavLocation& at, double heading) const {
        Particle p;
        p.x = at.position.x;
        p.y = at.position.y;
        p.z = at.position.z;
        p.zAnchor = p.z;
        p.cell = at.triangle;
        for (int i = 0; i < 3; ++i) p.barycentric[i] = static_cast<float>(at.barycentric[i]);
        p.heading = heading;
        p.floor = floorOfHeight(sample->map, p.z);
        return p;
    }
    const test::SampleBundle* sample = nullptr;
    std::optional<NavMeshLocator> locator;
    std::optional<MeshTransitionContext> context;
    LocalizerConfig config;
};

TEST_F(OfficeTransition, EveryMoveOfTheFilterHasADensity) {
    const NavMeshSampler sampler(sample->map.mesh);
    std::size_t moves = 0, covered = 0, onStairs = 0;
    for (const bool step : {true, false}) {
        SmoothingControl control;
        control.motion.step = step;
        control.motion.headingChange = step ? 0.4 : -0.2;
        control.turnSigmaRad = config.turnSigmaRad;
        for (std::uint64_t k = 0; k < 4000; ++k) {
            RandomStream random(7, step ? 1 : 2, k);
            Particle p = onMesh(sampler.sample(random.uniform(), random.uniform(), random.uniform()), 2.0 * std::numbers::pi * random.uniform() - std::numbers::pi);
            const SmoothingParticle from = recorded(p);
            if (!predictOnMesh(p, control.motion, config, *locator, sample->map, random)) continue;
            ++moves;
            onStairs += from.ground == static_cast<std::uint8_t>(NavSurfaceClass::Stair);
            const double l = meshTransitionLogDensity(from, recorded(p), control, config, *context);
            covered += l > -std::numeric_limits<double>::infinity();
        }
    }
    std::printf("%zu of %zu moves (%zu from stairs) have a density\n", covered, moves, onStairs);
    ASSERT_GT(moves, 5000u);
    EXPECT_GT(onStairs, 0u);
    EXPECT_GE(static_cast<double>(covered), kCoveredShare * static_cast<double>(moves));
}

TEST_F(OfficeTransition, IntegratesToOneAwayFromWallsAndIsZeroThroughThem) {
    const NavMeshSampler sampler(sample->map.mesh);
    SmoothingControl control;
    control.motion.step = true;
    control.motion.headingChange = 0.3;
    control.turnSigmaRad = config.turnSigmaRad;
    // A level point with 1.6 m of open floor all around it.
    std::optional<Particle> open;
    for (std::uint64_t k = 0; k < 5000 && !open; ++k) {
        RandomStream random(11, 0, k);
        const Particle p = onMesh(sampler.sample(random.uniform(), random.uniform(), random.uniform()), 1.0);
        if (sample->map.mesh.triangles[p.cell].surfaceClass != static_cast<std::uint8_t>(NavSurfaceClass::Floor)) continue;
        bool clear = true;
        for (int a = 0; a < 16 && clear; ++a) {
            const double angle = a * std::numbers::pi / 8.0;
            clear = locator->moveOnMesh({p.x, p.y, p.z}, p.cell, p.x + 1.6 * std::cos(angle), p.y + 1.6 * std::sin(angle)).outcome ==
                    MoveOutcome::Reached;
        }
        if (clear) open = p;
    }
    ASSERT_TRUE(open.has_value());
    const SmoothingParticle from = recorded(*open);
    // Σ f · dA · dh over a grid that holds the whole support (4σ: ±12° of heading, 0.1-1.3 m
    // along, ±0.6 m across).
    const double cell = 0.02, angleStep = 0.25 * std::numbers::pi / 180.0;
    double total = 0.0;
    for (double dx = -1.5; dx <= 1.5; dx += cell) {
        for (double dy = -1.5; dy <= 1.5; dy += cell) {
            const auto at = locator->locate({open->x + dx, open->y + dy, open->z}, 0.3);
            if (!at) continue;
            SmoothingParticle to = recorded(onMesh(*at, 0.0));
            for (double dh = -0.22; dh <= 0.22; dh += angleStep) {
                to.heading = static_cast<float>(open->heading + 0.3 + dh);
                const double l = meshTransitionLogDensity(from, to, control, config, *context);
                if (l > -std::numeric_limits<double>::infinity()) total += std::exp(l) * cell * cell * angleStep;
            }
        }
    }
    std::printf("integral of the step density around (%.2f, %.2f): %.4f\n", open->x, open->y, total);
    EXPECT_NEAR(total, 1.0, kIntegralTolerance);

    // The same step length and heading, but the straight line leaves the mesh (a wall) while its
    // end is walkable: no density.
    std::size_t walls = 0;
    for (std::uint64_t k = 0; k < 20000 && walls < 20; ++k) {
        RandomStream random(12, 0, k);
        const Particle p = onMesh(sampler.sample(random.uniform(), random.uniform(), random.uniform()), 2.0 * std::numbers::pi * random.uniform());
        const double heading = p.heading + control.motion.headingChange;
        const double tx = p.x + config.stepM * std::cos(heading), ty = p.y + config.stepM * std::sin(heading);
        if (sample->map.mesh.triangles[p.cell].surfaceClass != static_cast<std::uint8_t>(NavSurfaceClass::Floor)) continue;
        if (locator->moveOnMesh({p.x, p.y, p.z}, p.cell, tx, ty).outcome != MoveOutcome::Blocked) continue;
        const auto beyond = locator->locate({tx, ty, p.z}, 0.3);
        if (!beyond) continue;
        ++walls;
        const double l = meshTransitionLogDensity(recorded(p), recorded(onMesh(*beyond, heading)), control, config, *context);
        EXPECT_EQ(l, -std::numeric_limits<double>::infinity()) << "through a wall at (" << tx << ", " << ty << ")";
    }
    EXPECT_GE(walls, 5u);
}

TEST_F(OfficeTransition, NoFloorChangeWithoutStairsOrARide) {
    // A resting update: a particle right above another one on the next floor is not reachable,
    // the particle itself is.
    const double up = sample->map.floorElevations[1] - sample->map.floorElevations[0];
    SmoothingControl rest;
    rest.turnSigmaRad = config.turnSigmaRad;
    const NavMeshSampler sampler(sample->map.mesh);
    std::size_t stacked = 0;
    for (std::uint64_t k = 0; k < 5000 && stacked < 20; ++k) {
        RandomStream random(13, 0, k);
        const Particle p = onMesh(sampler.sample(random.uniform(), random.uniform(), random.uniform()), 0.5);
        if (p.floor != 0) continue;
        const auto above = locator->locate({p.x, p.y, p.z + up}, 0.3);
        if (!above) continue;
        ++stacked;
        EXPECT_GT(meshTransitionLogDensity(recorded(p), recorded(p), rest, config, *context), -std::numeric_limits<double>::infinity());
        EXPECT_EQ(meshTransitionLogDensity(recorded(p), recorded(onMesh(*above, 0.5)), rest, config, *context),
                  -std::numeric_limits<double>::infinity());
    }
    EXPECT_GE(stacked, 10u);
}

TEST_F(OfficeTransition, AnElevatorRideLandsAnywhereInTheTargetCabin) {
    const NavMeshView& mesh = sample->map.mesh;
    const ElevatorIndex& elevators = context->elevators;
    ASSERT_GE(elevators.stops.size(), 2u);
    const ElevatorIndex::Stop& lowest = elevators.stops[0];
    ASSERT_GE(lowest.stopCount, 2u);
    const std::uint32_t upperStop = lowest.firstStop + 1;
    const NavElevatorStop& here = mesh.elevatorStops[lowest.firstStop];
    const std::uint32_t cabin = mesh.cabinTriangles[here.firstCabin];
    const Particle p = onMesh(locator->locationOn(cabin, (mesh.vertices[mesh.triangles[cabin].v[0]].x + mesh.vertices[mesh.triangles[cabin].v[1]].x +
                                                         mesh.vertices[mesh.triangles[cabin].v[2]].x) / 3.0,
                                                        (mesh.vertices[mesh.triangles[cabin].v[0]].y + mesh.vertices[mesh.triangles[cabin].v[1]].y +
                                                         mesh.vertices[mesh.triangles[cabin].v[2]].y) / 3.0),
                              0.0);
    SmoothingControl ride;
    ride.turnSigmaRad = config.turnSigmaRad;
    ride.climb = elevators.stops[upperStop].z - p.zAnchor;  // the barometer says: one stop up
    // The filter's ride, then the density of where it landed.
    Particle moved = p;
    RandomStream random(14, 0, 0);
    ASSERT_TRUE(rideElevator(moved, moved.zAnchor + *ride.climb, config.elevatorMarginM, elevators, sample->map, random));
    const double l = meshTransitionLogDensity(recorded(p), recorded(moved), ride, config, *context);
    ASSERT_GT(l, -std::numeric_limits<double>::infinity());
    // Uniform over the cabin (1 / area) times the heading factor at no heading change.
    const double headingPeak = -std::log(config.turnSigmaRad) - 0.5 * std::log(2.0 * std::numbers::pi);
    EXPECT_NEAR(l, headingPeak - std::log(context->cabinArea[upperStop]), 1e-6);
    // Staying in the cabin below is not what the filter does when the barometer says "up".
    EXPECT_EQ(meshTransitionLogDensity(recorded(p), recorded(p), ride, config, *context), -std::numeric_limits<double>::infinity());
    // Without a climb the particle stays: in place it has a density, a stop up none.
    SmoothingControl stay = ride;
    stay.climb = 0.0;
    EXPECT_GT(meshTransitionLogDensity(recorded(p), recorded(p), stay, config, *context), -std::numeric_limits<double>::infinity());
    EXPECT_EQ(meshTransitionLogDensity(recorded(p), recorded(moved), stay, config, *context), -std::numeric_limits<double>::infinity());
}

TEST_F(OfficeTransition, AfterADeadlockTheParticlesStayedWhereTheyWere) {
    const NavMeshSampler sampler(sample->map.mesh);
    RandomStream random(15, 0, 0);
    const Particle p = onMesh(sampler.sample(random.uniform(), random.uniform(), random.uniform()), 0.2);
    SmoothingControl blocked;
    blocked.motion.step = true;
    blocked.motion.headingChange = 1.2;  // the turn the particles could not take
    blocked.turnSigmaRad = config.turnSigmaRad;
    blocked.allBlocked = true;
    const SmoothingParticle at = recorded(p);
    EXPECT_GT(meshTransitionLogDensity(at, at, blocked, config, *context), -std::numeric_limits<double>::infinity());
    SmoothingParticle turned = at, stepped = at;
    turned.heading = static_cast<float>(p.heading + 1.2);
    stepped.x += static_cast<float>(config.stepM);
    EXPECT_EQ(meshTransitionLogDensity(at, turned, blocked, config, *context), -std::numeric_limits<double>::infinity());
    EXPECT_EQ(meshTransitionLogDensity(at, stepped, blocked, config, *context), -std::numeric_limits<double>::infinity());
}

}  // namespace
}  // namespace libfloor::rt
