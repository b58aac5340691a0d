// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/logs/ilc_sensor_events.hpp>

#include "logs/log_text.hpp"

namespace libfloor::rt {

std::optional<int> floorFromName(std::string_view name) noexcept {
    if (name == "G" || name == "GF") return 0;
    if (name.size() < 2) return std::nullopt;
    int n = 0;
    const char first = name.front();
    const char last = name.back();
    if ((first == 'F' || first == 'L') && logtext::parseInt(name.substr(1), n) && n >= 1) return n - 1;
    if (first == 'B' && logtext::parseInt(name.substr(1), n) && n >= 1) return -n;
    if (last == 'F' && logtext::parseInt(name.substr(0, name.size() - 1), n) && n >= 1) return n - 1;
    if (last == 'B' && logtext::parseInt(name.substr(0, name.size() - 1), n) && n >= 1) return -n;
    return std::nullopt;
}

SensorEventLog toSensorEvents(const IlcWalk& walk) {
    SensorEventLog log;
    log.events.reserve(walk.accelerometer.size() + walk.gyroscope.size() + walk.magneticField.size() + walk.rotationVector.size() +
                       walk.wifiScans.size() + walk.beacons.size() + walk.waypoints.size());
    const auto at = [](std::int64_t tMs) { return SensorTime{tMs, std::nullopt}; };
    for (const IlcSensorSample& s : walk.accelerometer) log.events.emplace_back(AccelerometerEvent{at(s.tMs), s.values});
    for (const IlcSensorSample& s : walk.gyroscope) log.events.emplace_back(GyroscopeEvent{at(s.tMs), s.values});
    for (const IlcSensorSample& s : walk.magneticField) log.events.emplace_back(MagnetometerEvent{at(s.tMs), s.values});
    for (const IlcSensorSample& s : walk.rotationVector) log.events.emplace_back(RotationVectorEvent{at(s.tMs), s.values});
    for (const IlcWifiScan& scan : walk.wifiScans) {
        WifiScanEvent e{at(scan.tMs), {}};
        e.readings.reserve(scan.readings.size());
        for (const IlcWifiReading& r : scan.readings) e.readings.push_back({r.bssid, r.rssi, r.frequency, r.lastSeenMs});
        log.events.emplace_back(std::move(e));
    }
    for (const IlcBeaconReading& b : walk.beacons) {
        BleBeaconEvent e;
        e.time = at(b.tMs);
        e.uuid = b.uuid;
        e.major = b.major;
        e.minor = b.minor;
        e.mac = b.mac;
        e.rssi = b.rssi;
        e.txPower = b.txPower;
        log.events.emplace_back(std::move(e));
    }
    const std::optional<int> floor = floorFromName(walk.header.floorName);
    for (const IlcWaypoint& w : walk.waypoints) {
        log.events.emplace_back(GroundTruthEvent{at(w.tMs), GroundTruthFrame::LocalMetres, w.x, w.y, floor});
    }
    sortByTime(log);
    return log;
}

}  // namespace libfloor::rt
