// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// What `mapcompiler info` reports about a floorplan: counts per floor and for the building.
// Computed once as plain data, then printed for people or as JSON, so both always agree.

#include <libfloor/model/building.hpp>

#include <nlohmann/json_fwd.hpp>

#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace libfloor::cli {

struct FloorSummary {
    std::string id;
    std::string name;
    double elevation = 0.0;
    double height = 0.0;
    int addPolygons = 0;
    int removePolygons = 0;
    int walls = 0;
    int doors = 0;
    int windows = 0;
    int rooms = 0;
    int pois = 0;
    bool hasBackground = false;
};

struct BuildingSummary {
    std::string id;
    std::string name;
    std::optional<GeoOrigin> geoOrigin;
    int geoCorrespondences = 0;
    double northAngleDeg = 0.0;
    double groundAltitude = 0.0;
    std::vector<FloorSummary> floors;
    int stairs = 0;
    int escalators = 0;
    int ramps = 0;
    int elevators = 0;
    int accessPoints = 0;
    int accessPointsKnownPosition = 0;
    int accessPointsUnknownPosition = 0;
    int bssids = 0;
    int beacons = 0;
    int references = 0;
    int referenceScans = 0;
    int walks = 0;
    int walkWaypoints = 0;
    int walkScans = 0;
    int groundTruthPoints = 0;
};

BuildingSummary summarizeBuilding(const Building& building);

nlohmann::ordered_json toJson(const BuildingSummary& summary);

// Indented "key: value" lines, floors in file order.
void printSummary(std::ostream& stream, const BuildingSummary& summary);

}  // namespace libfloor::cli
