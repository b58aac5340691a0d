// SPDX-License-Identifier: Apache-2.0
#include "map_bundle/chunk_decoders.hpp"

namespace libfloor::rt::detail {

DecodeResult decodeAccessPoints(std::span<const std::byte> payload, std::size_t floorCount, std::vector<BundleAccessPoint>& out) {
    SectionedPayload p;
    if (auto r = p.open(payload, 3); !r.ok()) return r;
    std::vector<AccessPointRecord> records;
    std::vector<StringRef> bssids;
    if (auto r = p.records(0, "access points", records); !r.ok()) return r;
    if (auto r = p.records(1, "BSSIDs", bssids); !r.ok()) return r;
    if (records.size() > 0xFFFF) return decodeFailure(Status::InconsistentIndices, "more than 65535 access points");

    std::vector<BundleAccessPoint> result(records.size());
    std::uint32_t cursor = 0;
    for (std::size_t i = 0; i < records.size(); ++i) {
        const AccessPointRecord& rec = records[i];
        BundleAccessPoint& ap = result[i];
        const std::string name = "access point " + std::to_string(i);
        if (auto r = p.readString(rec.id, name + " id", ap.id); !r.ok()) return r;
        if (auto r = p.readString(rec.model, name + " model", ap.model); !r.ok()) return r;
        if (rec.firstBssid != cursor || rec.bssidCount > bssids.size() - cursor)
            return decodeFailure(Status::InconsistentIndices, name + ": BSSIDs [" + std::to_string(rec.firstBssid) + ", +" +
                                                                  std::to_string(rec.bssidCount) + ") do not continue at " +
                                                                  std::to_string(cursor) + " within " + std::to_string(bssids.size()));
        ap.bssids.resize(rec.bssidCount);
        for (std::uint32_t b = 0; b < rec.bssidCount; ++b)
            if (auto r = p.readString(bssids[cursor + b], name + " BSSID " + std::to_string(b), ap.bssids[b]); !r.ok()) return r;
        cursor += rec.bssidCount;
        if (rec.floor >= floorCount) return badFloor(name, rec.floor, floorCount);
        if (!allFinite({rec.x, rec.y, rec.z, rec.txPower, rec.exponent, rec.floorAttenuation, rec.doorAttenuation}))
            return decodeFailure(Status::InconsistentIndices, name + ": position or parameters are not finite");
        ap.hasPosition = rec.hasPosition != 0;
        ap.positionEstimated = ap.hasPosition && rec.positionEstimated != 0;
        ap.x = rec.x;
        ap.y = rec.y;
        ap.z = rec.z;
        ap.floor = rec.floor;
        ap.txPower = rec.txPower;
        ap.exponent = rec.exponent;
        ap.floorAttenuation = rec.floorAttenuation;
        for (int m = 0; m < 8; ++m) {
            if (!std::isfinite(rec.wallAttenuation[m]))
                return decodeFailure(Status::InconsistentIndices, name + ": wall attenuation is not finite");
            ap.wallAttenuation[m] = rec.wallAttenuation[m];
        }
        ap.doorAttenuation = rec.doorAttenuation;
    }
    out = std::move(result);
    return {};
}

}  // namespace libfloor::rt::detail
