// SPDX-License-Identifier: GPL-3.0-or-later
#include "building_summary.hpp"

#include "output.hpp"

#include <nlohmann/json.hpp>

namespace libfloor::cli {

namespace {

int count(std::size_t size) { return static_cast<int>(size); }

FloorSummary summarizeFloor(const Floor& floor) {
    FloorSummary summary;
    summary.id = floor.id;
    summary.name = floor.name;
    summary.elevation = floor.elevation;
    summary.height = floor.height;
    for (const FloorPolygon& polygon : floor.polygons) {
        if (polygon.role == PolygonRole::Add) ++summary.addPolygons;
        else ++summary.removePolygons;
    }
    summary.walls = count(floor.walls.size());
    for (const Wall& wall : floor.walls) {
        summary.doors += count(wall.doors.size());
        summary.windows += count(wall.windows.size());
    }
    summary.rooms = count(floor.rooms.size());
    summary.pois = count(floor.pois.size());
    summary.hasBackground = floor.background.has_value();
    return summary;
}

std::string quoted(const std::string& text) { return '"' + text + '"'; }

std::string describeGeoreference(const BuildingSummary& summary) {
    if (summary.geoOrigin) {
        const GeoOrigin& origin = *summary.geoOrigin;
        return "origin lat " + formatNumber(origin.latitude) + ", lon " + formatNumber(origin.longitude) + ", alt " +
               formatNumber(origin.altitude) + " m at local (" + formatNumber(origin.local.x) + ", " +
               formatNumber(origin.local.y) + ", " + formatNumber(origin.local.z) + "), rotation " +
               formatNumber(origin.rotationDeg) + " deg";
    }
    if (summary.geoCorrespondences > 0) return std::to_string(summary.geoCorrespondences) + " correspondences";
    return "none (the building is not placed on the globe)";
}

nlohmann::ordered_json floorToJson(const FloorSummary& floor) {
    nlohmann::ordered_json json;
    json["id"] = floor.id;
    json["name"] = floor.name;
    json["elevation"] = floor.elevation;
    json["height"] = floor.height;
    json["polygons"] = {{"add", floor.addPolygons}, {"remove", floor.removePolygons}};
    json["walls"] = floor.walls;
    json["doors"] = floor.doors;
    json["windows"] = floor.windows;
    json["rooms"] = floor.rooms;
    json["pois"] = floor.pois;
    json["background"] = floor.hasBackground;
    return json;
}

}  // namespace

BuildingSummary summarizeBuilding(const Building& building) {
    BuildingSummary summary;
    summary.id = building.id;
    summary.name = building.name;
    summary.geoOrigin = building.georeference.origin;
    summary.geoCorrespondences = count(building.georeference.correspondences.size());
    summary.northAngleDeg = building.northAngleDeg;
    summary.groundAltitude = building.groundAltitude;
    for (const Floor& floor : building.floors) summary.floors.push_back(summarizeFloor(floor));
    for (const Stair& stair : building.stairs) {
        switch (stair.kind) {
        case StairKind::Stair: ++summary.stairs; break;
        case StairKind::Escalator: ++summary.escalators; break;
        case StairKind::Ramp: ++summary.ramps; break;
        }
    }
    summary.elevators = count(building.elevators.size());
    summary.accessPoints = count(building.accessPoints.size());
    for (const AccessPoint& accessPoint : building.accessPoints) {
        if (accessPoint.position) ++summary.accessPointsKnownPosition;
        else ++summary.accessPointsUnknownPosition;
        summary.bssids += count(accessPoint.bssids.size());
    }
    summary.beacons = count(building.beacons.size());
    summary.references = count(building.references.size());
    for (const ReferenceMeasurement& reference : building.references) summary.referenceScans += count(reference.scans.size());
    summary.walks = count(building.walks.size());
    for (const ReferenceWalk& walk : building.walks) {
        summary.walkWaypoints += count(walk.waypoints.size());
        summary.walkScans += count(walk.scans.size());
    }
    summary.groundTruthPoints = count(building.groundTruth.size());
    return summary;
}

nlohmann::ordered_json toJson(const BuildingSummary& summary) {
    nlohmann::ordered_json json;
    json["id"] = summary.id;
    json["name"] = summary.name;
    nlohmann::ordered_json georeference;
    if (summary.geoOrigin) {
        const GeoOrigin& origin = *summary.geoOrigin;
        georeference["origin"] = {{"latitude", origin.latitude},
                                  {"longitude", origin.longitude},
                                  {"altitude", origin.altitude},
                                  {"local", {origin.local.x, origin.local.y, origin.local.z}},
                                  {"rotationDeg", origin.rotationDeg}};
    } else {
        georeference["origin"] = nullptr;
    }
    georeference["correspondences"] = summary.geoCorrespondences;
    json["georeference"] = georeference;
    json["northAngleDeg"] = summary.northAngleDeg;
    json["groundAltitude"] = summary.groundAltitude;
    json["floors"] = nlohmann::ordered_json::array();
    for (const FloorSummary& floor : summary.floors) json["floors"].push_back(floorToJson(floor));
    json["stairs"] = summary.stairs;
    json["escalators"] = summary.escalators;
    json["ramps"] = summary.ramps;
    json["elevators"] = summary.elevators;
    json["accessPoints"] = {{"total", summary.accessPoints},
                            {"knownPosition", summary.accessPointsKnownPosition},
                            {"unknownPosition", summary.accessPointsUnknownPosition},
                            {"bssids", summary.bssids}};
    json["beacons"] = summary.beacons;
    json["references"] = {{"total", summary.references}, {"scans", summary.referenceScans}};
    json["walks"] = {{"total", summary.walks}, {"waypoints", summary.walkWaypoints}, {"scans", summary.walkScans}};
    json["groundTruthPoints"] = summary.groundTruthPoints;
    return json;
}

void printSummary(std::ostream& stream, const BuildingSummary& summary) {
    stream << "building: " << (summary.id.empty() ? "(no id)" : summary.id) << ' ' << quoted(summary.name) << '\n';
    stream << "georeference: " << describeGeoreference(summary) << '\n';
    stream << "north angle: " << formatNumber(summary.northAngleDeg) << " deg\n";
    stream << "ground altitude: " << formatNumber(summary.groundAltitude) << " m\n";
    stream << "floors: " << summary.floors.size() << '\n';
    for (const FloorSummary& floor : summary.floors) {
        stream << "  " << floor.id << ' ' << quoted(floor.name) << ": elevation " << formatNumber(floor.elevation)
               << " m, height " << formatNumber(floor.height) << " m" << (floor.hasBackground ? ", background" : "")
               << '\n';
        stream << "    polygons: " << floor.addPolygons << " add, " << floor.removePolygons << " remove\n";
        stream << "    walls: " << floor.walls << ", doors: " << floor.doors << ", windows: " << floor.windows << '\n';
        stream << "    rooms: " << floor.rooms << ", points of interest: " << floor.pois << '\n';
    }
    stream << "stairs: " << summary.stairs << ", escalators: " << summary.escalators << ", ramps: " << summary.ramps
           << ", elevators: " << summary.elevators << '\n';
    stream << "access points: " << summary.accessPoints << " (" << summary.accessPointsKnownPosition
           << " with known position, " << summary.accessPointsUnknownPosition << " unknown; " << summary.bssids
           << " BSSIDs)\n";
    stream << "beacons: " << summary.beacons << '\n';
    stream << "reference measurements: " << summary.references << " (" << summary.referenceScans << " scans)\n";
    stream << "reference walks: " << summary.walks << " (" << summary.walkWaypoints << " waypoints, "
           << summary.walkScans << " scans)\n";
    stream << "ground truth points: " << summary.groundTruthPoints << '\n';
}

}  // namespace libfloor::cli
