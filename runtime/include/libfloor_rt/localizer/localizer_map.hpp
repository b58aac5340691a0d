// SPDX-License-Identifier: Apache-2.0
#pragma once

// What the localizer reads about a building: the navigation mesh (and grid), the floors'
// heights, the north angle, the Wi-Fi predictions at mesh (grid) vertices with the BSSIDs of
// each access point, beacons and the georeference. Large arrays are views (into a MapBundle's
// bytes, or into a mesh built with libfloor in a test) and must outlive the map; small tables
// are copied.

#include <libfloor_rt/map_bundle.hpp>
#include <libfloor_rt/nav_grid.hpp>
#include <libfloor_rt/nav_mesh.hpp>
#include <libfloor_rt/sensors/gps_observation.hpp>
#include <libfloor_rt/sensors/wifi_observation.hpp>

#include <optional>
#include <string>
#include <vector>

namespace libfloor::rt {

struct LocalizerBeacon {
    std::string key;   // as beaconKey() makes it from a reading: "uuid:major:minor" or the MAC
    double x = 0.0, y = 0.0, z = 0.0;
    double txPower = -59.0;  // dBm at 1 m
    double exponent = 2.0;
};

struct LocalizerMap {
    NavMeshView mesh;
    std::vector<double> floorElevations;  // index = floor index
    std::vector<std::string> floorNames;
    double northAngleRad = 1.5707963267948966;  // plan +x to north, counter-clockwise
    // Wi-Fi: predictions at mesh vertices (pointCount 0: none), and per AP index its BSSIDs.
    WifiPredictionView meshPredictions;
    std::vector<std::vector<std::string>> accessPointBssids;
    // The grid, for the random-walk transition.
    bool hasGrid = false;
    NavGridView grid;
    WifiPredictionView gridPredictions;
    std::vector<LocalizerBeacon> beacons;
    std::optional<GeoReference> geo;
};

// The localizer's view of an opened bundle (the bundle must outlive it).
LocalizerMap localizerMapOf(const MapBundle& bundle);

// BSSID -> access-point index for every BSSID of the map's access points.
BssidApTable bssidTableOf(const LocalizerMap& map);

// The floor whose elevation is nearest to z, the lower one on a tie (0 without floors).
std::uint16_t floorOfHeight(const LocalizerMap& map, double z) noexcept;

// Every problem that would make the localizer misbehave: no triangles, predictions whose point
// count does not match the mesh, an AP index beyond the BSSID table. Empty when usable.
std::string checkLocalizerMap(const LocalizerMap& map);

}  // namespace libfloor::rt
