// SPDX-License-Identifier: GPL-3.0-or-later
#include <libfloor/wifi/observations.hpp>

#include <libfloor/model/ids.hpp>

#include <cmath>
#include <map>
#include <set>
#include <tuple>

namespace libfloor {

std::string normalizeBssid(const std::string& bssid) {
    std::string out = bssid;
    for (char& c : out) {
        if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
    }
    return out;
}

int addAccessPointsForUnknownBssids(Building& building, const std::vector<ReferenceSample>& samples, int minReadings) {
    std::set<std::string> known;
    for (const AccessPoint& ap : building.accessPoints) {
        for (const std::string& b : ap.bssids) known.insert(normalizeBssid(b));
    }
    std::map<std::string, int> readings;
    for (const ReferenceSample& sample : samples) {
        for (const WifiReading& r : sample.readings) {
            const std::string bssid = normalizeBssid(r.bssid);
            if (!bssid.empty() && !known.contains(bssid)) ++readings[bssid];
        }
    }
    std::set<std::string> usedIds;
    forEachElementId(building, [&](const std::string& id, const std::string&) { usedIds.insert(id); });
    int added = 0;
    for (const auto& [bssid, count] : readings) {
        if (count < minReadings) continue;
        std::string base = "ap-";
        for (char c : bssid) {
            if ((c >= '0' && c <= '9') || (c >= 'a' && c <= 'z')) base += c;
        }
        std::string id = base;
        for (int n = 2; usedIds.contains(id); ++n) id = base + "-" + std::to_string(n);
        usedIds.insert(id);
        AccessPoint ap;
        ap.id = id;
        ap.bssids = {bssid};
        building.accessPoints.push_back(std::move(ap));
        ++added;
    }
    return added;
}

ObservationSet collectObservations(const WifiEnvironment& environment, const Building& building,
                                   const std::vector<ReferenceSample>& samples, std::vector<Diagnostic>& diagnostics) {
    ObservationSet set;
    set.readings.resize(building.accessPoints.size());

    std::map<std::string, std::size_t> apOfBssid;
    for (std::size_t i = 0; i < building.accessPoints.size(); ++i) {
        const AccessPoint& ap = building.accessPoints[i];
        for (const std::string& raw : ap.bssids) {
            const std::string bssid = normalizeBssid(raw);
            auto [it, inserted] = apOfBssid.emplace(bssid, i);
            if (!inserted && it->second != i) {
                Diagnostic d;
                d.severity = Severity::Warning;
                d.code = "wifi-bssid-shared";
                d.elementId = ap.id;
                d.pointer = jsonPointerOf(building, ap.id) + "/bssids";
                d.message = "BSSID " + bssid + " of access point '" + ap.id + "' also belongs to '" +
                            building.accessPoints[it->second].id + "': its readings count for the first only";
                diagnostics.push_back(std::move(d));
            }
        }
    }

    using PlaceKey = std::tuple<std::string, std::size_t, double, double, double>;
    std::map<PlaceKey, std::uint32_t> placeIndex;
    std::set<std::string> reported;
    std::vector<double> sum(building.accessPoints.size(), 0.0);
    std::vector<int> count(building.accessPoints.size(), 0);
    std::vector<std::size_t> touched;
    for (const ReferenceSample& sample : samples) {
        const auto floor = environment.floorIndex(sample.floor);
        if (!floor || !isFinite(sample.position)) {
            if (reported.insert(sample.sourceId).second) {
                Diagnostic d;
                d.code = floor ? "wifi-reference-position" : "wifi-reference-floor";
                d.elementId = sample.sourceId;
                d.pointer = jsonPointerOf(building, sample.sourceId);
                d.message = floor ? "reference '" + sample.sourceId + "' has a non-finite position: its scans are left out"
                                  : "reference '" + sample.sourceId + "' is on unknown floor '" + sample.floor +
                                        "': its scans are left out";
                diagnostics.push_back(std::move(d));
            }
            continue;
        }
        const Vec3 position = environment.toAbsolute(*floor, sample.position);
        const PlaceKey key{sample.sourceId, *floor, position.x, position.y, position.z};
        auto [it, inserted] = placeIndex.emplace(key, static_cast<std::uint32_t>(set.places.size()));
        if (inserted) set.places.push_back({sample.sourceId, *floor, position});

        touched.clear();
        for (const WifiReading& reading : sample.readings) {
            const auto ap = apOfBssid.find(normalizeBssid(reading.bssid));
            if (ap == apOfBssid.end()) continue;
            if (!std::isfinite(reading.rssi)) {
                Diagnostic d;
                d.severity = Severity::Warning;
                d.code = "wifi-reading-not-finite";
                d.elementId = sample.sourceId;
                d.pointer = jsonPointerOf(building, sample.sourceId);
                d.message = "reference '" + sample.sourceId + "' has a non-finite RSSI for " + reading.bssid + ": left out";
                diagnostics.push_back(std::move(d));
                continue;
            }
            if (count[ap->second] == 0) touched.push_back(ap->second);
            sum[ap->second] += reading.rssi;
            ++count[ap->second];
        }
        for (std::size_t ap : touched) {
            set.readings[ap].push_back({it->second, sum[ap] / count[ap]});
            sum[ap] = 0.0;
            count[ap] = 0;
        }
    }
    return set;
}

}  // namespace libfloor
