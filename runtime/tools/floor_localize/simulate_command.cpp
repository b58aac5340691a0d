// SPDX-License-Identifier: Apache-2.0
// floor-localize simulate: a simulated walk through a map bundle, written as a native sensor log
// with ground truth (docs/floor-localize.md).

#include <libfloor_rt/bundle_reader.hpp>
#include <libfloor_rt/map_bundle.hpp>
#include <libfloor_rt/number_format.hpp>
#include <libfloor_rt/simulation/bundle_walk.hpp>
#include <libfloor_rt/simulation/walk_simulator.hpp>
#include <libfloor_rt/simulation/waypoint_file.hpp>

#include "exit_code.hpp"
#include "tool_output.hpp"

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <system_error>

namespace {

using libfloor::rt::tool::ExitCode;
using libfloor::rt::tool::exitCodeOf;

using libfloor::rt::tool::jsonString;
using libfloor::rt::tool::saveAtomically;

using namespace libfloor::rt;

struct SimulateOptions {
    std::string bundle;
    std::string waypoints;
    std::string output;
    std::uint64_t seed = 1;
    std::optional<std::uint64_t> worldSeed;
    std::vector<double> worldP0, worldExponent, worldSlab, worldShadowing;  // MEAN,SD or SD,LENGTH
    double durationLimitS = 0.0;
    double phoneOffsetDb = 0.0;
    std::string pose = "portrait";
    bool noWifi = false;
    bool noBle = false;
};

// A --world-* option's two values into `a` and `b`: MEAN,SD (a finite, b ≥ 0) or, with
// `sdAndLength`, SD,LENGTH (a ≥ 0, b > 0). False, with a message naming the option, when not.
bool readPair(const std::vector<double>& values, const char* option, bool sdAndLength, double& a, double& b) {
    if (values.empty()) return true;
    const auto fail = [&](const char* why) {
        std::fprintf(stderr, "floor-localize simulate: %s: %s\n", option, why);
        return false;
    };
    if (values.size() != 2) return fail(sdAndLength ? "expected SD,LENGTH" : "expected MEAN,SD");
    if (!std::isfinite(values[0]) || !std::isfinite(values[1])) return fail("the values must be finite numbers");
    if (sdAndLength && values[0] < 0.0) return fail("the sd must be >= 0");
    if (sdAndLength && values[1] <= 0.0) return fail("the correlation length must be > 0 m");
    if (!sdAndLength && values[1] < 0.0) return fail("the sd must be >= 0");
    a = values[0];
    b = values[1];
    return true;
}

const char* floorChangeName(FloorChange via) {
    return via == FloorChange::Stairs ? "stairs" : via == FloorChange::Elevator ? "elevator" : "any";
}

ExitCode runSimulateCommand(const SimulateOptions& options) {
    BundleFile file;
    if (const Status s = file.open(options.bundle); s != Status::Ok) {
        std::fprintf(stderr, "floor-localize simulate: %s: cannot read the bundle (%s)\n", options.bundle.c_str(),
                     std::string(toString(s)).c_str());
        return exitCodeOf(s);
    }
    MapBundle bundle;
    if (const Status s = bundle.open(file.bytes()); s != Status::Ok) {
        std::fprintf(stderr, "floor-localize simulate: %s: %s: %s\n", options.bundle.c_str(), std::string(toString(s)).c_str(),
                     bundle.detail().c_str());
        return exitCodeOf(s);
    }
    std::vector<SimWaypoint> stops;
    std::vector<std::size_t> stopLines;
    if (!options.waypoints.empty()) {
        const WaypointFileResult parsed = readWaypointFile(options.waypoints);
        if (!parsed.ok) {
            std::fprintf(stderr, "floor-localize simulate: %s\n", parsed.error.c_str());
            return ExitCode::InvalidInput;
        }
        const ResolvedWaypoints resolved = resolveWaypoints(parsed, bundle, options.waypoints);
        if (!resolved.ok) {
            std::fprintf(stderr, "floor-localize simulate: %s\n", resolved.error.c_str());
            return ExitCode::InvalidInput;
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
    sim.wifi.phoneOffsetDb = options.phoneOffsetDb;
    RadioWorldOptions& world = sim.radioWorld;
    world.seed = options.worldSeed.value_or(options.seed);
    if (!readPair(options.worldP0, "--world-p0", false, world.txPowerDbm.mean, world.txPowerDbm.sd) ||
        !readPair(options.worldExponent, "--world-exponent", false, world.exponent.mean, world.exponent.sd) ||
        !readPair(options.worldSlab, "--world-slab", false, world.slabLossDb.mean, world.slabLossDb.sd) ||
        !readPair(options.worldShadowing, "--world-shadowing", true, world.shadowingSdDb, world.shadowingCorrelationM))
        return ExitCode::UsageError;

    const BundleSimulation result = simulateWalk(bundle, sim, stops);
    if (!result.ok) {
        std::string where;
        if (!stopLines.empty()) {
            const BundleWalkPlan probe = walkPlanOnBundle(bundle, stops);
            if (!probe.ok && probe.failedStop < stopLines.size())
                where = options.waypoints + ":" + std::to_string(stopLines[probe.failedStop]) + ": ";
        }
        std::fprintf(stderr, "floor-localize simulate: %s%s\n", where.c_str(), result.error.c_str());
        return ExitCode::InvalidInput;
    }
    const SimulatedWalk& walk = result.walk;
    std::vector<std::string> comments = {
        "simulated walk: floor-localize simulate, seed " + std::to_string(options.seed) + ", pose " + options.pose,
        "bundle building: " + bundle.metadata().buildingId,
        "TRUTH floor = the bundle's floor index; true steps " + std::to_string(walk.steps.size()) + ", walked " +
            std::to_string(walk.walkedLengthM) + " m"};
    if (sim.withWifi || sim.withBle) {
        for (std::string& line : describeRadioWorld(walk.radioWorld, sim.radioWorld)) comments.push_back(std::move(line));
        char perReading[160];
        std::snprintf(perReading, sizeof perReading,
                      "per reading: fast fading sd %.1f dB (Wi-Fi), %.1f dB (BLE); body %.1f dB behind the walker; "
                      "Wi-Fi below %.0f dBm unreported; the phone reads Wi-Fi %+.1f dB off",
                      sim.wifi.fastFadingSigmaDb, sim.ble.fastFadingSigmaDb, sim.wifi.bodyShadowDb, sim.wifi.sensitivityDbm,
                      sim.wifi.phoneOffsetDb);
        comments.emplace_back(perReading);
    }
    std::string error;
    if (!saveAtomically(options.output, simulatedLogText(walk, comments), error)) {
        std::fprintf(stderr, "floor-localize simulate: %s\n", error.c_str());
        return ExitCode::OutputError;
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
    std::printf("duration:            %s s\n", formatNumber(walk.durationS, 1).c_str());
    std::printf("walked:              %s m (horizontal)\n", formatNumber(walk.walkedLengthM, 2).c_str());
    std::printf("true steps:          %zu (%zu on stairs, %zu too soft to detect), %zu jolts while standing\n", walk.steps.size(),
                stairSteps, walk.softSteps, walk.jolts);
    std::printf("elevator rides:      %zu\n", rides);
    std::printf("wifi scans:          %zu, ble advertisements %zu, magnetic disturbance spots %zu\n", walk.wifiScans,
                walk.bleAdvertisements, walk.magneticSpots);
    if (sim.withWifi || sim.withBle)
        std::printf("radio world:         seed %llu, %zu APs (%zu at estimated positions, moved), %zu beacons\n",
                    static_cast<unsigned long long>(walk.radioWorld.seed), walk.radioWorld.accessPoints.size(),
                    walk.radioWorld.movedAccessPoints, walk.radioWorld.beacons.size());
    std::printf("events:              %zu -> %s\n", walk.log.events.size(), options.output.c_str());
    return ExitCode::Ok;
}

}  // namespace

void addSimulateCommand(CLI::App& app) {
    auto options = std::make_shared<SimulateOptions>();
    CLI::App* cmd = app.add_subcommand("simulate", "Simulate a walk through a map bundle and write it as a native sensor log");
    cmd->add_option("--bundle", options->bundle, "Map bundle (.floorbundle)")->required()->check(CLI::ExistingFile);
    cmd->add_option("--waypoints", options->waypoints, "Waypoint file: 'x y floor [dwell_s] [any|stairs|elevator]' per line")
        ->check(CLI::ExistingFile);
    cmd->add_option("--seed", options->seed, "Random seed of the walk (same seed, same log)");
    cmd->add_option("--world-seed", options->worldSeed, "Random seed of the radio world (default: --seed)");
    cmd->add_option("--world-p0", options->worldP0, "Access points' P0 ~ N(MEAN, SD^2) dBm (default -40,5)")->delimiter(',')->expected(2);
    cmd->add_option("--world-exponent", options->worldExponent, "Path-loss exponent ~ N(MEAN, SD^2) (default 2.5,0.4)")
        ->delimiter(',')
        ->expected(2);
    cmd->add_option("--world-slab", options->worldSlab, "Loss per slab ~ N(MEAN, SD^2) dB (default -15,4)")->delimiter(',')->expected(2);
    cmd->add_option("--world-shadowing", options->worldShadowing,
                    "Wi-Fi shadowing field: SD dB, exponential correlation LENGTH m (default 4,3)")
        ->delimiter(',')
        ->expected(2);
    cmd->add_option("--phone-offset", options->phoneOffsetDb,
                    "The phone reads every Wi-Fi access point this many dB high (+) or low (-); default 0")
        ->check(CLI::Range(-30.0, 30.0));
    cmd->add_option("--duration-limit", options->durationLimitS, "Stop recording after this many seconds")
        ->check(CLI::PositiveNumber);
    cmd->add_option("--pose", options->pose, "How the phone is held: portrait (45 deg), landscape (45 deg) or flat")
        ->check(CLI::IsMember({"portrait", "landscape", "flat"}));
    cmd->add_flag("--no-wifi", options->noWifi, "Record no Wi-Fi scans");
    cmd->add_flag("--no-ble", options->noBle, "Record no BLE advertisements");
    cmd->add_option("-o,--output", options->output, "The log to write")->required();
    cmd->callback([options]() {
        const libfloor::rt::tool::ExitCode rc = runSimulateCommand(*options);
        if (rc != libfloor::rt::tool::ExitCode::Ok) throw CLI::RuntimeError(libfloor::rt::tool::toInt(rc));
    });
}
