// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/simulation/simulation_scene.hpp>

#include <libfloor_rt/map_bundle.hpp>
#include <libfloor_rt/sensors/angles.hpp>

#include <algorithm>
#include <cmath>

namespace libfloor::rt {

int SimulationScene::floorAt(double z) const noexcept {
    // A landing half-way up (the typical stair) is a tie; heights interpolated along a flight
    // miss the exact half by rounding, so ties are decided within a tolerance.
    constexpr double kTieM = 1e-6;
    int best = 0;
    for (std::size_t i = 1; i < floors.size(); ++i) {
        const double d = std::abs(floors[i].elevation - z);
        const double bestD = std::abs(floors[static_cast<std::size_t>(best)].elevation - z);
        const bool lower = floors[i].elevation < floors[static_cast<std::size_t>(best)].elevation;
        if (d < bestD - kTieM || (std::abs(d - bestD) <= kTieM && lower)) best = static_cast<int>(i);
    }
    return best;
}

SimulationScene sceneFromBundle(const MapBundle& bundle) {
    SimulationScene scene;
    const BundleMetadata& meta = bundle.metadata();
    for (const BundleFloor& f : meta.floors) scene.floors.push_back({f.elevation, f.height > 0.0 ? f.height : 3.0, {}});
    for (const DisplayPolygon& p : bundle.display().polygons) {
        // Floor and outdoor areas carry a slab, holes remove it; stair and elevator outlines
        // lie inside the floor area and change nothing.
        if (p.role > 2 || p.floor >= scene.floors.size()) continue;
        SimOutline outline;
        outline.removed = p.role == 1;
        for (const auto& [x, y] : p.points) outline.points.emplace_back(x, y);
        scene.floors[p.floor].outlines.push_back(std::move(outline));
    }
    scene.northAngleRad = meta.northAngleDeg * kDegToRad;
    scene.groundAltitudeM = meta.groundAltitude;
    for (const DisplayWall& w : bundle.display().walls) {
        if (w.kind == 1) continue;  // railings and low walls do not block a signal at chest height
        scene.walls.push_back({w.floor, w.x0, w.y0, w.x1, w.y1, static_cast<std::uint8_t>(w.material < kSimMaterialCount ? w.material : 7)});
    }
    for (const BundleAccessPoint& ap : bundle.accessPoints()) {
        if (!ap.hasPosition || ap.bssids.empty()) continue;
        SimAccessPoint s;
        s.id = ap.id;
        s.bssids = ap.bssids;
        s.x = ap.x;
        s.y = ap.y;
        s.z = ap.z;
        s.floor = ap.floor;
        s.positionEstimated = ap.positionEstimated;
        scene.accessPoints.push_back(std::move(s));
    }
    for (const BundleBeacon& b : bundle.beacons()) {
        if (b.uuid.empty() && b.mac.empty()) continue;
        SimBeacon s;
        s.uuid = b.uuid;
        s.major = b.major < 0 ? 0 : b.major;
        s.minor = b.minor < 0 ? 0 : b.minor;
        s.mac = b.mac;
        s.x = b.x;
        s.y = b.y;
        s.z = b.z;
        s.floor = b.floor;
        s.txPower = std::isfinite(b.txPower) ? b.txPower : -59.0;
        scene.beacons.push_back(std::move(s));
    }
    return scene;
}

}  // namespace libfloor::rt
