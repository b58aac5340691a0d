// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/simulation/walk_simulator.hpp>

#include <libfloor_rt/logs/native_log.hpp>
#include <libfloor_rt/map_bundle.hpp>
#include <libfloor_rt/simulation/bundle_walk.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace libfloor::rt {

SimulatedWalk simulateWalk(const SimulationScene& scene, const WalkPlan& plan, const SimulationOptions& options) {
    SimulatedWalk walk;
    walk.plan = plan;
    SimRandom walkerRandom(options.seed, "walker");
    const Trajectory trajectory = buildTrajectory(plan, options.walker, walkerRandom);
    const double endS = options.durationLimitS ? std::clamp(*options.durationLimitS, 0.0, trajectory.durationS()) : trajectory.durationS();
    walk.durationS = endS;

    SimRandom poseRandom(options.seed, "pose");
    const PhonePoseModel pose(options.pose, poseRandom);
    SimRandom imuRandom(options.seed, "imu");
    synthesizeImu(trajectory, pose, options.imu, endS, imuRandom, walk.log);
    if (options.withMagnetometer) {
        SimRandom magRandom(options.seed, "magnetometer");
        const MagneticFieldModel field(scene, options.magnetometer, magRandom);
        walk.magneticSpots = field.spotCount();
        synthesizeMagnetometer(trajectory, pose, field, options.magnetometer, endS, magRandom, walk.log);
    }
    if (options.withBarometer) {
        SimRandom baroRandom(options.seed, "barometer");
        synthesizeBarometer(trajectory, scene.groundAltitudeM, options.barometer, endS, baroRandom, walk.log);
    }
    if (options.withWifi || options.withBle)
        walk.radioWorld = drawRadioWorld(scene, options.radioWorld, options.radioWorld.seed.value_or(options.seed));
    if (options.withWifi) {
        SimRandom wifiRandom(options.seed, "wifi");
        walk.wifiScans = synthesizeWifi(trajectory, scene, walk.radioWorld, options.wifi, endS, wifiRandom, walk.log);
    }
    if (options.withBle) {
        SimRandom bleRandom(options.seed, "ble");
        walk.bleAdvertisements = synthesizeBle(trajectory, scene, walk.radioWorld, options.ble, endS, bleRandom, walk.log);
    }
    const double interval = options.truthIntervalS >= 0.01 ? options.truthIntervalS : 0.5;
    for (std::int64_t i = 0;; ++i) {
        const double t = static_cast<double>(i) * interval;
        if (t > endS + 1e-9) break;
        const TrajectoryState s = trajectory.at(t);
        TruthSample truth{t, s.position.x, s.position.y, s.position.z,
                          scene.floors.empty() ? s.position.floor : scene.floorAt(s.position.z), s.headingRad, s.motion};
        walk.truth.push_back(truth);
        GroundTruthEvent e;
        e.time = {static_cast<std::int64_t>(std::llround(t * 1000.0)), std::nullopt};
        e.frame = GroundTruthFrame::LocalMetres;
        e.x = quantize(truth.x, 1e-3);
        e.y = quantize(truth.y, 1e-3);
        e.floor = truth.floor;
        walk.log.events.emplace_back(e);
    }
    for (const TrueStep& step : trajectory.steps()) {
        if (step.tS + step.durationS > endS) break;
        walk.steps.push_back(step);
        walk.softSteps += step.soft ? 1 : 0;
        walk.walkedLengthM += step.lengthM;
    }
    walk.jolts = trajectory.joltCount();
    sortByTime(walk.log);
    return walk;
}

std::string simulatedLogText(const SimulatedWalk& walk, std::span<const std::string> comments) {
    std::ostringstream out;
    NativeLogWriter writer(out);
    for (const std::string& c : comments) writer.comment(c);
    for (const SensorEvent& e : walk.log.events) writer.write(e);
    return out.str();
}

BundleSimulation simulateWalk(const MapBundle& bundle, const SimulationOptions& options, std::span<const SimWaypoint> stops) {
    BundleSimulation result;
    if (std::string why = checkRadioWorldOptions(options.radioWorld); !why.empty()) {
        result.error = why;
        return result;
    }
    const bool chosen = !stops.empty();
    std::vector<SimWaypoint> list = chosen ? std::vector<SimWaypoint>(stops.begin(), stops.end()) : defaultWalkStops(bundle, options.seed);
    if (list.size() < 2) {
        result.error = chosen ? "a walk needs at least two stops" : "the bundle has no walkable floor to pick a default walk on";
        return result;
    }
    BundleWalkPlan plan = walkPlanOnBundle(bundle, list);
    // A default stop the router cannot reach (a room label off the mesh, an island) is dropped;
    // stops the caller chose are never changed.
    while (!plan.ok && !chosen && list.size() > 2) {
        list.erase(list.begin() + static_cast<std::ptrdiff_t>(plan.failedStop));
        plan = walkPlanOnBundle(bundle, list);
    }
    if (!plan.ok) {
        result.error = plan.error;
        return result;
    }
    result.stops = plan.stops;
    result.walk = simulateWalk(sceneFromBundle(bundle), plan.plan, options);
    result.ok = true;
    return result;
}

}  // namespace libfloor::rt
