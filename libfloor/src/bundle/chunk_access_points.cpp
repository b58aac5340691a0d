// SPDX-License-Identifier: GPL-3.0-or-later
#include "bundle_chunks.hpp"
#include "sectioned_payload_writer.hpp"

namespace libfloor {

std::vector<std::byte> accessPointsChunk(const std::vector<rt::BundleAccessPoint>& accessPoints) {
    SectionedPayloadWriter payload;
    ByteWriter records;
    ByteWriter bssids;
    std::uint32_t bssidCount = 0;
    for (const rt::BundleAccessPoint& ap : accessPoints) {
        payload.putString(records, ap.id);
        payload.putString(records, ap.model);
        records.put(bssidCount);
        records.put(static_cast<std::uint32_t>(ap.bssids.size()));
        for (const std::string& bssid : ap.bssids) payload.putString(bssids, bssid);
        bssidCount += static_cast<std::uint32_t>(ap.bssids.size());
        records.put(ap.floor);
        records.put(static_cast<std::uint8_t>(ap.hasPosition ? 1 : 0));
        records.put(static_cast<std::uint8_t>(ap.positionEstimated ? 1 : 0));
        records.put(std::uint32_t{0});
        for (double v : {ap.x, ap.y, ap.z, ap.txPower, ap.exponent, ap.floorAttenuation}) records.put(v);
        for (float a : ap.wallAttenuation) records.put(a);
        records.put(ap.doorAttenuation);
        records.put(std::uint32_t{0});
    }
    payload.addSection(static_cast<std::uint32_t>(accessPoints.size()), sizeof(rt::AccessPointRecord), records);
    payload.addSection(bssidCount, sizeof(rt::StringRef), bssids);
    return payload.finish();
}

}  // namespace libfloor
