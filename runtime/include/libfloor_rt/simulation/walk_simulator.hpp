// SPDX-License-Identifier: Apache-2.0
#pragma once

// The walk simulator: a walker following a plan through a building, holding a phone whose
// sensors record what they would see. Output: the sensor events of the project's native log
// (ACC, GYR, MAG, BAR, WIFI, BLE and TRUTH lines with floor), the ground truth at full
// precision (with height and motion), and the steps really taken. Deterministic: the same
// scene, plan, options and seed give byte-identical logs.
//
//   simulateWalk(scene, plan, options)     hand-made scenes and plans (tests), no bundle needed
//   simulateWalk(bundle, options, stops)   routes between the stops on the bundle's navigation
//                                          mesh (walkRouteFromBundle); no stops: defaultWalkStops
//
// A scene without access points or beacons simply has no WIFI / BLE lines. The radio world
// (radio_world.hpp) is drawn from options.radioWorld with its own seed (default: the walk's), so
// one walk can be heard in several worlds and one world walked in several ways.

#include <libfloor_rt/sensors/sensor_events.hpp>
#include <libfloor_rt/simulation/barometer_synthesis.hpp>
#include <libfloor_rt/simulation/imu_synthesis.hpp>
#include <libfloor_rt/simulation/magnetometer_synthesis.hpp>
#include <libfloor_rt/simulation/phone_pose.hpp>
#include <libfloor_rt/simulation/radio_synthesis.hpp>
#include <libfloor_rt/simulation/radio_world.hpp>
#include <libfloor_rt/simulation/simulation_scene.hpp>
#include <libfloor_rt/simulation/trajectory.hpp>
#include <libfloor_rt/simulation/walk_plan.hpp>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace libfloor::rt {

class MapBundle;

struct SimulationOptions {
    std::uint64_t seed = 1;
    WalkerOptions walker;
    PhonePoseOptions pose;
    ImuOptions imu;
    MagnetometerOptions magnetometer;
    BarometerOptions barometer;
    RadioWorldOptions radioWorld;  // what the transmitters send; its own seed, or the walk's
    WifiSynthesisOptions wifi;
    BleSynthesisOptions ble;
    bool withMagnetometer = true;
    bool withBarometer = true;
    bool withWifi = true;
    bool withBle = true;
    double truthIntervalS = 0.5;   // TRUTH lines (the thesis scores the estimate every 500 ms)
    std::optional<double> durationLimitS;  // stop recording after this long
};

struct TruthSample {
    double tS = 0.0;
    double x = 0.0, y = 0.0, z = 0.0;  // z: absolute height of the ground under the walker
    int floor = 0;                     // the scene's floor index (bundle floor index)
    double headingRad = 0.0;
    SimMotion motion = SimMotion::Standing;
};

struct SimulatedWalk {
    SensorEventLog log;               // sorted by time
    std::vector<TruthSample> truth;   // every truthIntervalS, the same points as the TRUTH lines
    std::vector<TrueStep> steps;      // taken within the recorded time
    std::size_t softSteps = 0;        // of those, too soft to detect
    std::size_t jolts = 0;            // false-step jolts while standing
    double durationS = 0.0;
    double walkedLengthM = 0.0;       // horizontal, within the recorded time
    std::size_t wifiScans = 0;
    std::size_t bleAdvertisements = 0;
    std::size_t magneticSpots = 0;
    RadioWorld radioWorld;            // the one the scans and advertisements were heard in (when any)
    WalkPlan plan;
};

SimulatedWalk simulateWalk(const SimulationScene& scene, const WalkPlan& plan, const SimulationOptions& options);

// The log as native-log text, with comment lines (seed, duration, steps) after the header.
std::string simulatedLogText(const SimulatedWalk& walk, std::span<const std::string> comments = {});

struct BundleSimulation {
    bool ok = false;
    std::string error;      // why not: a stop off the mesh, no route between two stops, ...
    SimulatedWalk walk;
    std::vector<SimWaypoint> stops;
};

// Everything the walk needs is copied into it: the bundle may be closed afterwards. Options the
// radio world cannot use (checkRadioWorldOptions) are an error.
BundleSimulation simulateWalk(const MapBundle& bundle, const SimulationOptions& options, std::span<const SimWaypoint> stops = {});

}  // namespace libfloor::rt
