// SPDX-License-Identifier: Apache-2.0
#pragma once

// What the walk simulator needs to know about a building, as plain tables: floors, north,
// the walls (for radio attenuation and magnetic disturbances), the access points with their
// propagation parameters, and the BLE beacons. sceneFromBundle() fills it from a map bundle;
// tests build it by hand.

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

struct SimAccessPoint {
    std::string id;
    std::vector<std::string> bssids;  // lower case; one reading per BSSID (virtual APs)
    double x = 0.0, y = 0.0, z = 0.0;  // absolute
    int floor = 0;
    double txPower = -40.0;            // P0, dBm at 1 m
    double exponent = 2.5;
    double floorAttenuation = 0.0;     // dB per floor crossed (≤ 0)
    std::array<double, kSimMaterialCount> wallAttenuation{};  // dB per wall (≤ 0)
    // Whether the AP's model has these terms (ldcw, eld-empiric: walls; all but ld: floors). A
    // term the model lacks is simulated with the defaults below: real walls always attenuate.
    bool floorsModelled = false;
    bool wallsModelled = false;
};

struct SimBeacon {
    std::string uuid;  // lower case, may be empty when mac is set
    int major = 0, minor = 0;
    std::string mac;
    double x = 0.0, y = 0.0, z = 0.0;
    int floor = 0;
    double txPower = -59.0;  // dBm at 1 m
    double exponent = 2.0;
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

// The thesis's example attenuations (Fig. 2.23: drywall −1, door −3, window −4, concrete −8 dB),
// extended to the other materials: the simulator's stand-in where the bundle has no value.
std::array<double, kSimMaterialCount> defaultWallAttenuationDb() noexcept;
inline constexpr double kDefaultFloorAttenuationDb = -15.0;

// Floors, north angle, ground altitude, display walls, access points with a position and at
// least one BSSID, and beacons, from a decoded bundle.
SimulationScene sceneFromBundle(const MapBundle& bundle);

}  // namespace libfloor::rt
