// SPDX-License-Identifier: Apache-2.0
#pragma once

// Hand-made scenes and walk plans for the simulator tests: no bundle needed.

#include <libfloor_rt/simulation/simulation_scene.hpp>
#include <libfloor_rt/simulation/walk_plan.hpp>

#include <numbers>
#include <vector>

namespace libfloor::rt::test {

// Two floors 3 m apart, a 20 m x 10 m outline of concrete, a drywall across the middle of
// floor 0, one access point per floor, one beacon.
inline SimulationScene twoFloorScene() {
    SimulationScene scene;
    scene.floors = {{0.0, 3.0}, {3.0, 3.0}};
    scene.northAngleRad = 70.0 * std::numbers::pi / 180.0;
    scene.groundAltitudeM = 300.0;
    for (int f = 0; f < 2; ++f) {
        scene.walls.push_back({f, 0, 0, 20, 0, 0});
        scene.walls.push_back({f, 20, 0, 20, 10, 0});
        scene.walls.push_back({f, 20, 10, 0, 10, 0});
        scene.walls.push_back({f, 0, 10, 0, 0, 0});
    }
    scene.walls.push_back({0, 10, 0, 10, 6, 2});  // drywall, open between y = 6 and 10
    SimAccessPoint a;
    a.id = "ap-a";
    a.bssids = {"02:00:00:00:00:01", "02:00:00:00:00:02"};
    a.x = 3;
    a.y = 3;
    a.z = 2.5;
    a.floor = 0;
    scene.accessPoints.push_back(a);
    SimAccessPoint b = a;
    b.id = "ap-b";
    b.bssids = {"02:00:00:00:00:11"};
    b.x = 17;
    b.y = 7;
    b.z = 5.5;
    b.floor = 1;
    scene.accessPoints.push_back(b);
    SimBeacon beacon;
    beacon.uuid = "f7826da6-4fa2-4e98-8024-bc5b71e0893e";
    beacon.major = 1;
    beacon.minor = 7;
    beacon.x = 10;
    beacon.y = 8;
    beacon.z = 2.0;
    scene.beacons.push_back(beacon);
    return scene;
}

// A loop on floor 0 around the drywall (≈44 m with corners), `laps` times, dwelling 3 s at the start.
inline std::vector<SimWaypoint> loopStops(int laps) {
    std::vector<SimWaypoint> stops;
    stops.push_back({{2, 2, 0, 0}, 3.0});
    for (int i = 0; i < laps; ++i) {
        stops.push_back({{18, 2, 0, 0}});
        stops.push_back({{18, 8, 0, 0}});
        stops.push_back({{2, 8, 0, 0}});
        stops.push_back({{2, 2, 0, 0}});
    }
    return stops;
}

// Floor 0 → up a straight 4.8 m flight (16 treads of 30 cm, 3 m rise) → floor 1 → back down by
// elevator.
inline std::vector<SimWaypoint> stairsAndElevatorStops() {
    return {
        {{2, 2, 0, 0}, 2.0},
        {{10, 8, 0, 0}},
        {{12, 8, 0, 0}},
        {{16.8, 8, 3, 1}},          // the flight
        {{18, 3, 3, 1}, 4.0},
        {{14, 3, 0, 0}, 2.0, FloorChange::Elevator},  // ride down at (18, 3), then walk
    };
}

}  // namespace libfloor::rt::test
