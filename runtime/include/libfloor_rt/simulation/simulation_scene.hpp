// SPDX-License-Identifier: Apache-2.0
#pragma once

// What the walk simulator needs to know about a building as built, as plain tables: floors,
// north, the walls (for radio attenuation and magnetic disturbances), the access points' and
// BLE beacons' positions and names. sceneFromBundle() fills it from a map bundle; tests build
// it by hand.

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace libfloor::rt {

class MapBundle;

inline constexpr std::size_t kSimMaterialCount = 8;  // DisplayWall::material order

// A polygon of a floor's outline: added slab area, or a hole cut out of it.
struct SimOutline {
    bool removed = false;
    std::vector<std::pair<double, double>> points;
};

struct SimFloor {
    double elevation = 0.0;  // absolute height of the walking surface, metres
    double height = 3.0;
    std::vector<SimOutline> outlines;  // where the floor's slab is; none: everywhere
};

struct SimWall {
    int floor = 0;
    double x0 = 0.0, y0 = 0.0, x1 = 0.0, y1 = 0.0;
    std::uint8_t material = 7;  // concrete, brick, drywall, wood, glass, metallized glass, metal, unknown
};

// An access point as built: where it is and what it calls itself. What it sends is the radio
// world's (radio_world.hpp), never the bundle's fitted parameters.
struct SimAccessPoint {
    std::string id;
    std::vector<std::string> bssids;  // lower case; one reading per BSSID (virtual APs)
    double x = 0.0, y = 0.0, z = 0.0;  // absolute
    int floor = 0;
    bool positionEstimated = false;    // the position is a fit's estimate: the building gave none
};

struct SimBeacon {
    std::string uuid;  // lower case, may be empty when mac is set
    int major = 0, minor = 0;
    std::string mac;
    double x = 0.0, y = 0.0, z = 0.0;
    int floor = 0;
    double txPower = -59.0;  // the calibrated RSSI at 1 m the beacon advertises, dBm
};

struct SimulationScene {
    std::vector<SimFloor> floors;
    double northAngleRad = 1.5707963267948966;  // from the plan's +x axis to (magnetic) north, counter-clockwise
    double groundAltitudeM = 0.0;               // above sea level, of elevation 0
    std::vector<SimWall> walls;
    std::vector<SimAccessPoint> accessPoints;
    std::vector<SimBeacon> beacons;

    // The floor whose walking surface is nearest in height to z (a walker half-way up a flight
    // changes floor at mid-height; ties go to the lower floor), or 0 without floors.
    int floorAt(double z) const noexcept;
};

// Floors, north angle, ground altitude, display walls, access points with a position and at
// least one BSSID (the position marked when the bundle's fit estimated it), and beacons, from a
// decoded bundle. None of the bundle's fitted propagation parameters.
SimulationScene sceneFromBundle(const MapBundle& bundle);

}  // namespace libfloor::rt
