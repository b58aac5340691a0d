// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/sensors/ble_observation.hpp>

#include <algorithm>

namespace libfloor::rt {

std::string beaconKey(const BleBeaconEvent& event) {
    if (!event.uuid.empty()) return event.uuid + ":" + std::to_string(event.major) + ":" + std::to_string(event.minor);
    return event.mac;
}

bool RecentBeacons::onReading(const BleBeaconEvent& event) {
    std::string key = beaconKey(event);
    if (key.empty() || event.rssi >= 0 || event.rssi < -130) return false;
    const auto it = std::lower_bound(m_latest.begin(), m_latest.end(), key,
                                     [](const BeaconReading& r, const std::string& k) { return r.key < k; });
    if (it != m_latest.end() && it->key == key) {
        if (event.time.tMs >= it->tMs) *it = {std::move(key), event.time.tMs, event.rssi, event.txPower};
    } else {
        m_latest.insert(it, {std::move(key), event.time.tMs, event.rssi, event.txPower});
    }
    return true;
}

void RecentBeacons::collect(std::int64_t nowMs, std::vector<BeaconReading>& out) const {
    out.clear();
    for (const BeaconReading& r : m_latest) {
        if (r.tMs <= nowMs && nowMs - r.tMs <= m_maxAgeMs) out.push_back(r);
    }
}

}  // namespace libfloor::rt
