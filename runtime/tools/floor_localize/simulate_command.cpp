// SPDX-License-Identifier: Apache-2.0
// floor-localize simulate: a simulated walk through a map bundle, written as a native sensor log
// with ground truth (docs/floor-localize.md).

#include <libfloor_rt/bundle_reader.hpp>
#include <libfloor_rt/map_bundle.hpp>
#include <libfloor_rt/simulation/bundle_walk.hpp>
#include <libfloor_rt/simulation/walk_simulator.hpp>
#include <libfloor_rt/simulation/waypoint_file.hpp>

#include "tool_output.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <system_error>

namespace {

using libfloor::rt::tool::jsonString;
using libfloor::rt::tool::saveAtomically;

using namespace libfloor::rt;

struct SimulateOptions {
    std::string bundle;
    std::string waypoints;
    std::string output;
    std::uint64_t seed = 1;
    double durationLimitS = 0.0;
    std::string pose = "portrait";
    bool noWifi = false;
    bool noBle = false;
};

const char* floorChangeName(FloorChange via) {
    return via == FloorChange::Stairs ? "stairs" : via == FloorChange::Elevator ? "elevator" : "any";
}

int runSimulateCommand(const SimulateOptions& options) {
    BundleFile file;
    if (const Status s = file.open(options.bundle); s != Status::Ok) {
        std::fprintf(stderr, "floor-localize simulate: %s: cannot read the bundle (%s)\n", options.bundle.c_str(),
                     std::string(toString(s)).c_str());
        return 1;
    }
    MapBundle bundle;
    if (const Status s = bundle.open(file.bytes()); s != Status::Ok) {
        std::fprintf(stderr, "floor-localize simulate: %s: %s: %s\n", options.bundle.c_str(), std::string(toString(s)).c_str(),
                     bundle.detail().c_str());
        return 1;
    }
    std::vector<SimWaypoint> stops;
    std::vector<std::size_t> stopLines;
    if (!options.waypoints.empty()) {
        const WaypointFileResult parsed = readWaypointFile(options.waypoints);
        if (!parsed.ok) {
            std::fprintf(stderr, "floor-localize simulate: %s\n", parsed.error.c_str());
            return 1;
        }
        const ResolvedWaypoints resolved = resolveWaypoints(parsed, bundle, options.waypoints);
        if (!resolved.ok) {
            std::fprintf(stderr, "floor-localize simulate: %s\n", resolved.error.c_str());
            return 1;
        }
        stops = resolved.stops;
        for (const WaypointLine& w : parsed.lines) stopLines.push_back(w.line);
    }
    SimulationOptions sim;
    sim.seed = options.seed;
    if (options.durationLimitS > 0.0) sim.durationLimitS = options.durationLimitS;
    sim.pose.kind = options.pose == "flat" ? PhonePoseKind::Flat : options.pose == "landscape" ? PhonePoseKind::Landscape : PhonePoseKind::Portrait;
    if (sim.pose.kind == PhonePoseKind::Flat) sim.pose.tiltDeg = 0.0;
    sim.withWifi = !options.noWifi;
    sim.withBle = !options.noBle;

    const BundleSimulation result = simulateWalk(bundle, sim, stops);
    if (!result.ok) {
        std::string where;
        if (!stopLines.empty()) {
            const BundleWalkPlan probe = walkPlanOnBundle(bundle, stops);
            if (!probe.ok && probe.failedStop < stopLines.size())
                where = options.waypoints + ":" + std::to_string(stopLines[probe.failedStop]) + ": ";
        }
        std::fprintf(stderr, "floor-localize simulate: %s%s\n", where.c_str(), result.error.c_str());
        return 1;
    }
    const SimulatedWalk& walk = result.walk;
    const std::vector<std::string> comments = {
        "simulated walk: floor-localize simulate, seed " + std::to_string(options.seed) + ", pose " + options.pose,
        "bundle building: " + bundle.metadata().buildingId,
        "TRUTH floor = the bundle's floor index; true steps " + std::to_string(walk.steps.size()) + ", walked " +
            std::to_string(walk.walkedLengthM) + " m"};
    std::string error;
    if (!saveAtomically(options.output, simulatedLogText(walk, comments), error)) {
        std::fprintf(stderr, "floor-localize simulate: %s\n", error.c_str());
        return 1;
    }
    std::size_t stairSteps = 0;
    for (const TrueStep& s : walk.steps) stairSteps += s.stairs ? 1 : 0;
    std::size_t rides = 0;  // within the recorded time
    for (std::size_t i = 0; i < walk.truth.size(); ++i)
        rides += walk.truth[i].motion == SimMotion::Elevator && (i == 0 || walk.truth[i - 1].motion != SimMotion::Elevator);
    std::printf("bundle:              %s (%s, %zu floors)\n", options.bundle.c_str(), bundle.metadata().buildingId.c_str(),
                bundle.metadata().floors.size());
    std::printf("stops:               %zu%s\n", result.stops.size(), options.waypoints.empty() ? " (default walk)" : "");
    for (std::size_t i = 0; i < result.stops.size(); ++i) {
        const SimWaypoint& w = result.stops[i];
        std::printf("  %2zu  %8.2f %8.2f  floor %d  dwell %5.1f s  via %s\n", i + 1, w.point.x, w.point.y, w.point.floor, w.dwellS,
                    floorChangeName(w.via));
    }
    std::printf("duration:            %.1f s\n", walk.durationS);
    std::printf("walked:              %.2f m (horizontal)\n", walk.walkedLengthM);
    std::printf("true steps:          %zu (%zu on stairs, %zu too soft to detect), %zu jolts while standing\n", walk.steps.size(),
                stairSteps, walk.softSteps, walk.jolts);
    std::printf("elevator rides:      %zu\n", rides);
    std::printf("wifi scans:          %zu, ble advertisements %zu, magnetic disturbance spots %zu\n", walk.wifiScans,
                walk.bleAdvertisements, walk.magneticSpots);
    std::printf("events:              %zu -> %s\n", walk.log.events.size(), options.output.c_str());
    return 0;
}

}  // namespace

void addSimulateCommand(CLI::App& app) {
    auto options = std::make_shared<SimulateOptions>();
    CLI::App* cmd = app.add_subcommand("simulate", "Simulate a walk through a map bundle and write it as a native sensor log");
    cmd->add_option("--bundle", options->bundle, "Map bundle (.floorbundle)")->required()->check(CLI::ExistingFile);
    cmd->add_option("--waypoints", options->waypoints, "Waypoint file: 'x y floor [dwell_s] [any|stairs|elevator]' per line")
        ->check(CLI::ExistingFile);
    cmd->add_option("--seed", options->seed, "Random seed (same seed, same log)");
    cmd->add_option("--duration-limit", options->durationLimitS, "Stop recording after this many seconds")
        ->check(CLI::PositiveNumber);
    cmd->add_option("--pose", options->pose, "How the phone is held: portrait (45 deg), landscape (45 deg) or flat")
        ->check(CLI::IsMember({"portrait", "landscape", "flat"}));
    cmd->add_flag("--no-wifi", options->noWifi, "Record no Wi-Fi scans");
    cmd->add_flag("--no-ble", options->noBle, "Record no BLE advertisements");
    cmd->add_option("-o,--output", options->output, "The log to write")->required();
    cmd->callback([options]() {
        const int rc = runSimulateCommand(*options);
        if (rc != 0) throw CLI::RuntimeError(rc);
    });
}
