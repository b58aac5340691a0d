// SPDX-License-Identifier: Apache-2.0
#pragma once

// BLE beacons for the filter's evaluation: the same models as Wi-Fi apply (thesis L4332). A
// beacon advertises at ≈2 Hz by itself, so there are no scans: the newest reading of every
// beacon heard within the age limit forms the observation.

#include <libfloor_rt/sensors/sensor_events.hpp>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace libfloor::rt {

// "uuid:major:minor" for iBeacons, else the MAC; empty when the reading has neither.
std::string beaconKey(const BleBeaconEvent& event);

struct BeaconReading {
    std::string key;
    std::int64_t tMs = 0;
    int rssi = 0;
    std::optional<int> txPower;
};

class RecentBeacons {
public:
    explicit RecentBeacons(std::int64_t maxAgeMs = 2000) : m_maxAgeMs(maxAgeMs) {}

    // Returns false for a reading without identity or with an out-of-range RSSI.
    bool onReading(const BleBeaconEvent& event);
    // The beacons heard within the age limit at `nowMs`, newest reading each, ordered by key.
    void collect(std::int64_t nowMs, std::vector<BeaconReading>& out) const;
    std::size_t knownBeacons() const noexcept { return m_latest.size(); }

private:
    std::int64_t m_maxAgeMs;
    std::vector<BeaconReading> m_latest;  // sorted by key
};

}  // namespace libfloor::rt
