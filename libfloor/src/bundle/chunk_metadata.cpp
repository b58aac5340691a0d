// SPDX-License-Identifier: GPL-3.0-or-later
#include "bundle_chunks.hpp"
#include "sectioned_payload_writer.hpp"

#include <libfloor/model/georeference.hpp>

#include <cmath>

namespace libfloor {

std::uint16_t floorIndexOf(const Building& building, const std::string& floorId) {
    for (std::size_t i = 0; i < building.floors.size(); ++i)
        if (building.floors[i].id == floorId) return static_cast<std::uint16_t>(i);
    return 0;
}

namespace {

// The source georeference names the WGS-84 position of some building-frame point `local`; the
// bundle gives that of the frame's origin (what the runtime's conversions start from).
GeoPosition frameOriginOf(const GeoOrigin& o) { return geoPositionOf(o, Vec2{0.0, 0.0}); }

}  // namespace

std::vector<std::byte> metadataChunk(const Building& building, const BuildParameters& parameters) {
    SectionedPayloadWriter payload;
    ByteWriter record;
    payload.putString(record, building.id);
    payload.putString(record, building.name);
    record.put(building.northAngleDeg);
    record.put(building.groundAltitude);
    // A georeference given by correspondences only is stored as the origin fitted to them.
    const std::optional<GeoOrigin> origin = effectiveGeoOrigin(building.georeference);
    record.put(std::uint32_t{origin ? 1u : 0u});
    record.put(std::uint32_t{0});
    const GeoOrigin o = origin.value_or(GeoOrigin{});
    const GeoPosition frameOrigin = frameOriginOf(o);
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
