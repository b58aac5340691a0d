// SPDX-License-Identifier: Apache-2.0
#include "map_bundle/chunk_decoders.hpp"

namespace libfloor::rt::detail {

DecodeResult decodeBeacons(std::span<const std::byte> payload, std::size_t floorCount, std::vector<BundleBeacon>& out) {
    SectionedPayload p;
    if (auto r = p.open(payload, 2); !r.ok()) return r;
    std::vector<BeaconRecord> records;
    if (auto r = p.records(0, "beacons", records); !r.ok()) return r;
    std::vector<BundleBeacon> result(records.size());
    for (std::size_t i = 0; i < records.size(); ++i) {
        const BeaconRecord& rec = records[i];
        BundleBeacon& beacon = result[i];
        const std::string name = "beacon " + std::to_string(i);
        if (auto r = p.readString(rec.id, name + " id", beacon.id); !r.ok()) return r;
        if (auto r = p.readString(rec.uuid, name + " uuid", beacon.uuid); !r.ok()) return r;
        if (auto r = p.readString(rec.mac, name + " mac", beacon.mac); !r.ok()) return r;
        if (rec.floor >= floorCount) return badFloor(name, rec.floor, floorCount);
        if (rec.major < -1 || rec.major > 0xFFFF || rec.minor < -1 || rec.minor > 0xFFFF)
            return decodeFailure(Status::InconsistentIndices, name + ": major/minor outside -1..65535");
        if (!allFinite({rec.x, rec.y, rec.z, rec.txPower, rec.exponent}))
            return decodeFailure(Status::InconsistentIndices, name + ": position or parameters are not finite");
        beacon.major = rec.major;
        beacon.minor = rec.minor;
        beacon.floor = rec.floor;
        beacon.x = rec.x;
        beacon.y = rec.y;
        beacon.z = rec.z;
        beacon.txPower = rec.txPower;
        beacon.exponent = rec.exponent;
    }
    out = std::move(result);
    return {};
}

}  // namespace libfloor::rt::detail
