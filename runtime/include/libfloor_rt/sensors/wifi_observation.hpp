// SPDX-License-Identifier: Apache-2.0
#pragma once

// A Wi-Fi scan made ready for the filter's evaluation:
//  - readings the phone reports from its cache (last seen long before the scan) are dropped;
//  - BSSIDs of the same physical access point (virtual APs: one radio, several networks, MACs
//    differing in the last byte) are merged into one reading per AP by the mean (or median) of
//    their RSSIs, which stabilizes the RSSI without delay (thesis L4378-4390). Which BSSID
//    belongs to which AP is the caller's table (the map bundle supplies it);
//  - a scan older than the age limit is not used at all (thesis: stale Wi-Fi is dropped, not
//    reused with a larger σ, L9081-9098); a scan is handed out once.

#include <libfloor_rt/sensors/sensor_events.hpp>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

namespace libfloor::rt {

struct BssidToAp {
    std::string_view bssid;
    std::uint32_t apIndex = 0;
};

// BSSID -> access-point index, sorted for binary search.
class BssidApTable {
public:
    BssidApTable() = default;
    // Malformed BSSIDs are left out (invalidEntries() counts them); a BSSID listed twice keeps
    // its first AP.
    explicit BssidApTable(std::span<const BssidToAp> entries);

    std::optional<std::uint32_t> find(std::string_view bssid) const noexcept;
    std::size_t size() const noexcept { return m_entries.size(); }
    std::size_t invalidEntries() const noexcept { return m_invalid; }

private:
    struct Entry {
        std::uint64_t mac;
        std::uint32_t apIndex;
    };
    std::vector<Entry> m_entries;
    std::size_t m_invalid = 0;
};

enum class VapMerge { Mean, Median };

struct WifiObservationConfig {
    std::int64_t maxReadingAgeMs = 2000;  // a reading last seen earlier than this before the scan is cached, not measured
    std::int64_t maxScanAgeMs = 3000;     // a scan older than this is stale
    VapMerge merge = VapMerge::Mean;
};

struct ApReading {
    std::uint32_t apIndex = 0;
    double rssi = 0.0;        // dBm, merged over the AP's BSSIDs
    std::uint32_t bssids = 0; // how many BSSIDs were merged
};

struct WifiObservation {
    std::int64_t tMs = 0;
    std::vector<ApReading> readings;  // ascending apIndex
    std::size_t unknownBssids = 0;
    std::size_t staleReadings = 0;
};

// Builds the observation of one scan into `out` (its storage is reused: no allocation once it
// has grown to the largest scan).
void makeWifiObservation(const WifiScanEvent& scan, const BssidApTable& table, const WifiObservationConfig& config,
                         WifiObservation& out);

// Keeps the newest scan and hands it out once, while it is fresh.
class FreshWifiObservation {
public:
    explicit FreshWifiObservation(WifiObservationConfig config = {}) : m_config(config) {}

    void onScan(const WifiScanEvent& scan, const BssidApTable& table);
    // The newest scan if it is no older than maxScanAgeMs at `nowMs` and was not taken before.
    const WifiObservation* take(std::int64_t nowMs) noexcept;

private:
    WifiObservationConfig m_config;
    WifiObservation m_observation;
    bool m_has = false;
    bool m_taken = false;
};

}  // namespace libfloor::rt
