// SPDX-License-Identifier: GPL-3.0-or-later
// The walk simulator: how fast the default walks of the samples are simulated (seconds of walk
// per second of computing, routing included), what routing the stops alone costs, and how many
// events and bytes of log a minute of walk makes.
#include <libfloor/bundle/map_build.hpp>
#include <libfloor/io/floorplan_json.hpp>

#include <libfloor_rt/map_bundle.hpp>
#include <libfloor_rt/simulation/bundle_walk.hpp>
#include <libfloor_rt/simulation/walk_simulator.hpp>

#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;
using namespace libfloor;

double secondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

}  // namespace

int main() {
    for (const char* sample : {"samples/office/office.floorplan.json", "samples/museum/museum.floorplan.json"}) {
        const LoadResult loaded = loadFloorplan(std::string(FLOOR_SOURCE_DIR) + "/" + sample);
        if (!loaded.building) {
            std::fprintf(stderr, "%s: cannot load\n", sample);
            return 1;
        }
        MapBuildOptions buildOptions;
        buildOptions.includeGrid = false;
        const MapBuildResult built = buildMapBundle(*loaded.building, buildOptions);
        rt::MapBundle bundle;
        if (!built.ok || bundle.open(built.bundle) != rt::Status::Ok) {
            std::fprintf(stderr, "%s: cannot build or open the bundle\n", sample);
            return 1;
        }
        constexpr int kSeeds = 5;
        double walkSeconds = 0.0, computeSeconds = 0.0, planSeconds = 0.0, textSeconds = 0.0;
        std::size_t events = 0, bytes = 0;
        for (int seed = 1; seed <= kSeeds; ++seed) {
            auto start = Clock::now();
            const auto stops = rt::defaultWalkStops(bundle, static_cast<std::uint64_t>(seed));
            const rt::BundleWalkPlan plan = rt::walkPlanOnBundle(bundle, stops);
            planSeconds += secondsSince(start);
            start = Clock::now();
            rt::SimulationOptions options;
            options.seed = static_cast<std::uint64_t>(seed);
            const rt::BundleSimulation sim = rt::simulateWalk(bundle, options);
            computeSeconds += secondsSince(start);
            if (!sim.ok || !plan.ok) {
                std::fprintf(stderr, "%s seed %d: %s\n", sample, seed, sim.error.c_str());
                return 1;
            }
            start = Clock::now();
            const std::string text = rt::simulatedLogText(sim.walk);
            textSeconds += secondsSince(start);
            walkSeconds += sim.walk.durationS;
            events += sim.walk.log.events.size();
            bytes += text.size();
        }
        std::printf("%s: %d default walks, %.0f s of walk\n", sample, kSeeds, walkSeconds);
        std::printf("  simulate (route + sensors): %.3f s total, %.0f s of walk per s\n", computeSeconds, walkSeconds / computeSeconds);
        std::printf("  of which routing the stops: %.3f s\n", planSeconds);
        std::printf("  log text:                   %.3f s, %.0f events and %.0f KiB per minute of walk\n", textSeconds,
                    static_cast<double>(events) / walkSeconds * 60.0, static_cast<double>(bytes) / walkSeconds * 60.0 / 1024.0);
    }
    return 0;
}
