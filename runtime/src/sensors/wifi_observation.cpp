// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/sensors/wifi_observation.hpp>

#include <libfloor_rt/sensors/mac_address.hpp>

#include <algorithm>

namespace libfloor::rt {

BssidApTable::BssidApTable(std::span<const BssidToAp> entries) {
    m_entries.reserve(entries.size());
    for (const BssidToAp& e : entries) {
        if (const auto mac = parseMacAddress(e.bssid)) {
            m_entries.push_back({*mac, e.apIndex});
        } else {
            ++m_invalid;
        }
    }
    std::stable_sort(m_entries.begin(), m_entries.end(), [](const Entry& a, const Entry& b) { return a.mac < b.mac; });
    m_entries.erase(std::unique(m_entries.begin(), m_entries.end(), [](const Entry& a, const Entry& b) { return a.mac == b.mac; }),
                    m_entries.end());
}

std::optional<std::uint32_t> BssidApTable::find(std::string_view bssid) const noexcept {
    const auto mac = parseMacAddress(bssid);
    if (!mac) return std::nullopt;
    const auto it = std::lower_bound(m_entries.begin(), m_entries.end(), *mac, [](const Entry& e, std::uint64_t m) { return e.mac < m; });
    if (it == m_entries.end() || it->mac != *mac) return std::nullopt;
    return it->apIndex;
}

void makeWifiObservation(const WifiScanEvent& scan, const BssidApTable& table, const WifiObservationConfig& config,
                         WifiObservation& out) {
    out.tMs = scan.time.tMs;
    out.readings.clear();
    out.unknownBssids = 0;
    out.staleReadings = 0;
    // Collect (ap, rssi) pairs, then merge runs of the same AP.
    for (const WifiReading& r : scan.readings) {
        if (r.lastSeenMs && scan.time.tMs - *r.lastSeenMs > config.maxReadingAgeMs) {
            ++out.staleReadings;
            continue;
        }
        const auto ap = table.find(r.bssid);
        if (!ap) {
            ++out.unknownBssids;
            continue;
        }
        out.readings.push_back({*ap, static_cast<double>(r.rssi), 1});
    }
    std::sort(out.readings.begin(), out.readings.end(), [](const ApReading& a, const ApReading& b) {
        return a.apIndex != b.apIndex ? a.apIndex < b.apIndex : a.rssi < b.rssi;
    });
    std::size_t write = 0;
    for (std::size_t begin = 0; begin < out.readings.size();) {
        std::size_t end = begin;
        double sum = 0.0;
        while (end < out.readings.size() && out.readings[end].apIndex == out.readings[begin].apIndex) sum += out.readings[end++].rssi;
        const std::size_t n = end - begin;
        double merged = sum / static_cast<double>(n);
        if (config.merge == VapMerge::Median) {
            const std::size_t mid = begin + n / 2;  // the run is sorted by RSSI
            merged = n % 2 == 1 ? out.readings[mid].rssi : (out.readings[mid - 1].rssi + out.readings[mid].rssi) / 2.0;
        }
        out.readings[write++] = {out.readings[begin].apIndex, merged, static_cast<std::uint32_t>(n)};
        begin = end;
    }
    out.readings.resize(write);
}

void FreshWifiObservation::onScan(const WifiScanEvent& scan, const BssidApTable& table) {
    if (m_has && scan.time.tMs < m_observation.tMs) return;  // an older scan arriving late
    makeWifiObservation(scan, table, m_config, m_observation);
    m_has = true;
    m_taken = false;
}

const WifiObservation* FreshWifiObservation::take(std::int64_t nowMs) noexcept {
    if (!m_has || m_taken) return nullptr;
    if (nowMs - m_observation.tMs > m_config.maxScanAgeMs) return nullptr;
    m_taken = true;
    return &m_observation;
}

}  // namespace libfloor::rt
