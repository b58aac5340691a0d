// SPDX-License-Identifier: GPL-3.0-or-later
#include "bundle_chunks.hpp"
#include "sectioned_payload_writer.hpp"

#include <cmath>

namespace libfloor {

std::uint16_t floorIndexOf(const Building& building, const std::string& floorId) {
    for (std::size_t i = 0; i < building.floors.size(); ++i)
        if (building.floors[i].id == floorId) return static_cast<std::uint16_t>(i);
    return 0;
}

namespace {

struct GeoPoint {
    double latitude = 0.0;
    double longitude = 0.0;
};

// The source georeference names the WGS-84 position of some building-frame point `local`; the
// bundle gives that of the frame's origin (what the runtime's conversions start from). The
// offset is metres, so the local ellipsoid radii are exact enough (WGS-84, a few km at most).
GeoPoint frameOriginOf(const GeoOrigin& o) {
    constexpr double kPi = 3.14159265358979323846;
    constexpr double a = 6378137.0;
    constexpr double e2 = 6.69437999014e-3;
    const double theta = o.rotationDeg * kPi / 180.0;  // from east to the plan's x axis
    const double dx = -o.local.x;
    const double dy = -o.local.y;
    const double east = dx * std::cos(theta) - dy * std::sin(theta);
    const double north = dx * std::sin(theta) + dy * std::cos(theta);
    const double phi = o.latitude * kPi / 180.0;
    const double w = 1.0 - e2 * std::sin(phi) * std::sin(phi);
    const double meridian = a * (1.0 - e2) / (w * std::sqrt(w));
    const double normal = a / std::sqrt(w);
    GeoPoint p;
    p.latitude = o.latitude + north / meridian * 180.0 / kPi;
    const double cosPhi = std::cos(phi);
    p.longitude = o.longitude + (std::abs(cosPhi) > 1e-12 ? east / (normal * cosPhi) * 180.0 / kPi : 0.0);
    return p;
}

}  // namespace

std::vector<std::byte> metadataChunk(const Building& building, const BuildParameters& parameters) {
    SectionedPayloadWriter payload;
    ByteWriter record;
    payload.putString(record, building.id);
    payload.putString(record, building.name);
    record.put(building.northAngleDeg);
    record.put(building.groundAltitude);
    const std::optional<GeoOrigin>& origin = building.georeference.origin;
    record.put(std::uint32_t{origin ? 1u : 0u});
    record.put(std::uint32_t{0});
    const GeoOrigin o = origin.value_or(GeoOrigin{});
    const GeoPoint frameOrigin = frameOriginOf(o);
    record.put(frameOrigin.latitude);
    record.put(frameOrigin.longitude);
    record.put(o.altitude - o.local.z);
    record.put(o.local.x);
    record.put(o.local.y);
    record.put(o.local.z);
    // The source gives the angle from east to the plan's x axis; the bundle the reverse.
    record.put(origin ? -o.rotationDeg : 0.0);
    payload.addSection(1, sizeof(rt::MetaBuildingRecord), record);

    ByteWriter floors;
    for (const Floor& floor : building.floors) {
        payload.putString(floors, floor.id);
        payload.putString(floors, floor.name);
        floors.put(floor.elevation);
        floors.put(floor.height);
    }
    payload.addSection(static_cast<std::uint32_t>(building.floors.size()), sizeof(rt::MetaFloorRecord), floors);

    ByteWriter params;
    for (const auto& [key, value] : parameters) {
        payload.putString(params, key);
        payload.putString(params, value);
    }
    payload.addSection(static_cast<std::uint32_t>(parameters.size()), sizeof(rt::MetaParameterRecord), params);
    return payload.finish();
}

}  // namespace libfloor
