// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/localizer/localizer_map.hpp>

#include <libfloor_rt/sensors/angles.hpp>

#include <cmath>
#include <string>

namespace libfloor::rt {

LocalizerMap localizerMapOf(const MapBundle& bundle) {
    LocalizerMap map;
    map.mesh = bundle.navMesh();
    for (const BundleFloor& f : bundle.metadata().floors) {
        map.floorElevations.push_back(f.elevation);
        map.floorNames.push_back(f.name.empty() ? f.id : f.name);
    }
    map.northAngleRad = bundle.metadata().northAngleDeg * kDegToRad;
    // The views carry the per-point sigma along (empty when the bundle has no WSMV/WSGV).
    map.meshPredictions = bundle.meshPredictions();
    for (const BundleAccessPoint& ap : bundle.accessPoints()) map.accessPointBssids.push_back(ap.bssids);
    map.hasGrid = bundle.hasNavGrid();
    if (map.hasGrid) map.grid = bundle.navGrid();
    map.gridPredictions = bundle.gridPredictions();
    for (const BundleBeacon& b : bundle.beacons()) {
        LocalizerBeacon beacon;
        if (!b.uuid.empty() && b.major >= 0 && b.minor >= 0)
            beacon.key = b.uuid + ":" + std::to_string(b.major) + ":" + std::to_string(b.minor);
        else
            beacon.key = b.mac;
        if (beacon.key.empty()) continue;
        beacon.x = b.x;
        beacon.y = b.y;
        beacon.z = b.z;
        beacon.txPower = b.txPower;
        beacon.exponent = b.exponent;
        map.beacons.push_back(std::move(beacon));
    }
    if (const auto& origin = bundle.metadata().geoOrigin) {
        GeoReference geo;
        geo.latitudeDeg = origin->latitude;
        geo.longitudeDeg = origin->longitude;
        geo.altitudeM = bundle.metadata().groundAltitude;
        geo.rotationRad = origin->rotationDeg * kDegToRad;
        map.geo = geo;
    }
    return map;
}

BssidApTable bssidTableOf(const LocalizerMap& map) {
    std::vector<BssidToAp> entries;
    for (std::size_t ap = 0; ap < map.accessPointBssids.size(); ++ap)
        for (const std::string& bssid : map.accessPointBssids[ap]) entries.push_back({bssid, static_cast<std::uint32_t>(ap)});
    return BssidApTable(entries);
}

std::uint16_t floorOfHeight(const LocalizerMap& map, double z) noexcept {
    // The floor whose elevation is nearest, the lower one on a tie (a landing half-way up): the
    // rule the walk simulator labels its truth with. On split levels (the museum's L1 1.2 m above
    // L0) a rule "the highest surface at most 1 m above" called a walker L1 from 0.2 m up the
    // ramp and the lower floor up to 1 m below the upper one, so it disagreed with both ends.
    std::size_t best = 0;
    constexpr double kTieM = 1e-6;
    for (std::size_t f = 1; f < map.floorElevations.size(); ++f) {
        const double d = std::abs(map.floorElevations[f] - z);
        const double bestD = std::abs(map.floorElevations[best] - z);
        if (d < bestD - kTieM || (std::abs(d - bestD) <= kTieM && map.floorElevations[f] < map.floorElevations[best])) best = f;
    }
    return static_cast<std::uint16_t>(best);
}

namespace {

std::string checkPredictions(const WifiPredictionView& view, std::size_t points, std::size_t accessPoints, const char* what) {
    if (view.pointCount == 0) return {};
    const std::string name = std::string(what) + " Wi-Fi predictions";
    if (view.pointCount != points)
        return name + " cover " + std::to_string(view.pointCount) + " points but the model has " + std::to_string(points) +
               " vertices";
    if (view.pointStart.size() != static_cast<std::size_t>(view.pointCount) + 1)
        return name + ": the point index has " + std::to_string(view.pointStart.size()) + " entries, expected " +
               std::to_string(view.pointCount + 1);
    if (view.accessPointCount > accessPoints)
        return name + " refer to " + std::to_string(view.accessPointCount) + " access points but the map lists BSSIDs for " +
               std::to_string(accessPoints);
    if (view.pointStart.back() > view.accessPoint.size() || view.accessPoint.size() != view.rssi.size())
        return name + ": the value arrays are shorter than the point index says";
    for (std::size_t p = 0; p + 1 < view.pointStart.size(); ++p)
        if (view.pointStart[p] > view.pointStart[p + 1]) return name + ": the point index descends at point " + std::to_string(p);
    for (const std::uint16_t ap : view.accessPoint)
        if (ap >= view.accessPointCount) return name + " name access point " + std::to_string(ap) + " beyond the table";
    if (!view.sigma.empty() && view.sigma.size() != view.pointCount)
        return name + " carry a sigma for " + std::to_string(view.sigma.size()) + " points, expected " +
               std::to_string(view.pointCount);
    if (!view.sigma.empty() && !(view.sigmaStep > 0.0f)) return name + ": the sigma step is not positive";
    return {};
}

}  // namespace

std::string checkLocalizerMap(const LocalizerMap& map) {
    if (map.mesh.triangles.empty()) return "the navigation mesh has no triangles: nothing is walkable";
    for (std::size_t t = 0; t < map.mesh.triangles.size(); ++t) {
        const NavTriangle& tri = map.mesh.triangles[t];
        for (const std::uint32_t v : tri.v)
            if (v >= map.mesh.vertices.size())
                return "navigation mesh triangle " + std::to_string(t) + " names vertex " + std::to_string(v) + " beyond the " +
                       std::to_string(map.mesh.vertices.size()) + " vertices";
        for (const std::int32_t nb : tri.neighbour)
            if (nb != kNavNoNeighbour && (nb < 0 || static_cast<std::size_t>(nb) >= map.mesh.triangles.size()))
                return "navigation mesh triangle " + std::to_string(t) + " has neighbour " + std::to_string(nb) + " beyond the mesh";
    }
    for (std::size_t s = 0; s < map.mesh.elevatorStops.size(); ++s) {
        const NavElevatorStop& stop = map.mesh.elevatorStops[s];
        if (static_cast<std::size_t>(stop.firstCabin) + stop.cabinCount > map.mesh.cabinTriangles.size())
            return "elevator stop " + std::to_string(s) + " lists cabin triangles beyond the cabin table";
    }
    for (const std::uint32_t t : map.mesh.cabinTriangles)
        if (t >= map.mesh.triangles.size()) return "an elevator cabin names triangle " + std::to_string(t) + " beyond the mesh";
    if (std::string e = checkPredictions(map.meshPredictions, map.mesh.vertices.size(), map.accessPointBssids.size(), "mesh");
        !e.empty())
        return e;
    if (map.hasGrid) {
        if (std::string e = checkPredictions(map.gridPredictions, map.grid.vertices.size(), map.accessPointBssids.size(), "grid");
            !e.empty())
            return e;
    }
    return {};
}

}  // namespace libfloor::rt
