// SPDX-License-Identifier: GPL-3.0-or-later
// Navigation mesh: build time, size (compare thesis Tables 6.15/6.16) and the cost of the
// runtime's per-particle queries (locate from scratch, locate from a cached triangle, move).
// Measured 2026-12 (RelWithDebInfo, 2 shared cores): generated 5 floors x 100 x 100 m (39 143 m²
// walkable): walkable surface 11.6-13.5 s, mesh 0.5-0.8 s, 57 594 triangles, 45 217 vertices,
// 2.5 MiB (45.7 B per triangle), peak RSS 36 MiB; locate ~3-4 µs, locateNear ~4-5 µs, move
// ~0.2-0.5 µs per particle. Office 1 440 triangles / 63.7 KiB; museum 2 447 / 104.7 KiB.
#include "common/process_memory.hpp"

#include <libfloor/generate/building_generator.hpp>
#include <libfloor/io/floorplan_json.hpp>
#include <libfloor/nav/nav_mesh.hpp>
#include <libfloor/nav/nav_mesh_statistics.hpp>

#include <libfloor_rt/nav_mesh_locator.hpp>
#include <libfloor_rt/nav_mesh_sampler.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <string>

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// Peak resident memory, printed after each build: it bounds what building the structure costs
// beyond the structure itself.
using libfloor::bench::peakResidentMiB;

void measure(const std::string& name, const libfloor::Building& building) {
    auto t0 = Clock::now();
    const libfloor::WalkableSurface surface = libfloor::computeWalkableSurface(building);
    const double surfaceSeconds = secondsSince(t0);
    t0 = Clock::now();
    const libfloor::NavMesh mesh = libfloor::buildNavMesh(building, surface);
    const double meshSeconds = secondsSince(t0);
    const libfloor::NavMeshStatistics statistics = libfloor::computeNavMeshStatistics(mesh);
    std::printf("%s: %zu floors, walkable %.0f m², surface %.2f s, mesh %.2f s, peak RSS so far %.1f MiB\n", name.c_str(),
                building.floors.size(), statistics.area, surfaceSeconds, meshSeconds, peakResidentMiB());
    std::printf("  %zu triangles, %zu vertices, %zu elevator stops, %.1f KiB (%.1f B per triangle), %zu diagnostics\n",
                statistics.triangles, statistics.vertices, statistics.elevatorStops, static_cast<double>(statistics.bytes) / 1024.0,
                static_cast<double>(statistics.bytes) / static_cast<double>(std::max<std::size_t>(1, statistics.triangles)),
                surface.diagnostics.size() + mesh.diagnostics.size());
    for (const auto& row : statistics.rows)
        std::printf("    %-8s %-9s %6zu triangles %6zu vertices %8.1f m² %8.1f KiB\n", row.floorId.c_str(),
                    std::string(libfloor::toString(row.surfaceClass)).c_str(), row.triangles, row.vertices, row.area,
                    static_cast<double>(row.bytes) / 1024.0);
    if (mesh.triangles.empty()) return;

    t0 = Clock::now();
    const libfloor::rt::NavMeshLocator locator(mesh.view());
    const libfloor::rt::NavMeshSampler sampler(mesh.view());
    std::printf("  runtime index built in %.2f ms\n", secondsSince(t0) * 1e3);

    constexpr int kQueries = 10000;
    std::mt19937_64 random(42);
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    std::normal_distribution<double> step(1.4, 0.2);
    std::vector<libfloor::rt::NavLocation> particles;
    for (int i = 0; i < kQueries; ++i) particles.push_back(sampler.sample(uniform(random), uniform(random), uniform(random)));
    std::vector<std::pair<double, double>> targets;
    for (const auto& p : particles) {
        const double heading = uniform(random) * 2 * std::numbers::pi, d = step(random);
        targets.emplace_back(p.position.x + d * std::cos(heading), p.position.y + d * std::sin(heading));
    }

    std::size_t found = 0;
    t0 = Clock::now();
    for (const auto& p : particles) found += locator.locate(p.position).has_value();
    const double locateNs = secondsSince(t0) * 1e9 / kQueries;

    std::size_t near = 0;
    t0 = Clock::now();
    for (std::size_t i = 0; i < particles.size(); ++i) {
        const libfloor::rt::NavPosition target{targets[i].first, targets[i].second, particles[i].position.z};
        near += locator.locateNear(target, particles[i].triangle, 2.5).has_value();
    }
    const double nearNs = secondsSince(t0) * 1e9 / kQueries;

    std::size_t reached = 0;
    t0 = Clock::now();
    for (std::size_t i = 0; i < particles.size(); ++i)
        reached += locator.moveOnMesh(particles[i].position, particles[i].triangle, targets[i].first, targets[i].second).outcome ==
                   libfloor::rt::MoveOutcome::Reached;
    const double moveNs = secondsSince(t0) * 1e9 / kQueries;

    t0 = Clock::now();
    double sink = 0.0;
    for (int i = 0; i < kQueries; ++i) sink += sampler.sample(uniform(random), uniform(random), uniform(random)).position.x;
    const double sampleNs = secondsSince(t0) * 1e9 / kQueries;

    std::printf("  %d random queries: locate %.0f ns (%zu found), locateNear (1.4 m step, BFS radius 2.5 m) %.0f ns (%zu found),\n"
                "  moveOnMesh %.0f ns (%zu reached, the rest blocked by walls), sample %.0f ns (checksum %.1f)\n",
                kQueries, locateNs, found, nearNs, near, moveNs, reached, sampleNs, sink);
}

}  // namespace

int main(int argc, char** argv) {
    libfloor::GeneratorOptions options;  // 5 floors, 100 m x 100 m, 50 APs
    measure("generated 5 floors 100x100 m", libfloor::generateBuilding(options));
    for (const char* sample : {"office", "museum"}) {
        const auto loaded = libfloor::loadFloorplan(std::string(FLOOR_SOURCE_DIR) + "/samples/" + sample + "/" + sample + ".floorplan.json");
        if (loaded.building) measure(sample, *loaded.building);
    }
    for (int i = 1; i < argc; ++i) {
        const auto loaded = libfloor::loadFloorplan(argv[i]);
        if (loaded.building) measure(argv[i], *loaded.building);
    }
    return 0;
}
