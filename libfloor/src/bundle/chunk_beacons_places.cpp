// SPDX-License-Identifier: GPL-3.0-or-later
#include "bundle_chunks.hpp"
#include "sectioned_payload_writer.hpp"

#include <algorithm>
#include <cmath>

namespace libfloor {

namespace {

double elevationOf(const Building& building, const std::string& floorId) {
    const Floor* floor = findFloor(building, floorId);
    return floor != nullptr ? floor->elevation : 0.0;
}

bool inside(const std::vector<Vec2>& polygon, Vec2 p) {
    bool in = false;
    for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
        const Vec2 a = polygon[i];
        const Vec2 b = polygon[j];
        if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) in = !in;
    }
    return in;
}

// A point inside the room for its label: the area centroid when it lies inside (convex and most
// other rooms), else the middle of the widest inside span of the horizontal line through it.
Vec2 labelPoint(const std::vector<Vec2>& polygon) {
    if (polygon.empty()) return {};
    double area = 0.0, cx = 0.0, cy = 0.0;
    for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
        const double cross = polygon[j].x * polygon[i].y - polygon[i].x * polygon[j].y;
        area += cross;
        cx += (polygon[j].x + polygon[i].x) * cross;
        cy += (polygon[j].y + polygon[i].y) * cross;
    }
    if (std::abs(area) < 1e-12) return polygon.front();
    const Vec2 centroid{cx / (3 * area), cy / (3 * area)};
    if (inside(polygon, centroid)) return centroid;
    std::vector<double> xs;
    for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
        const Vec2 a = polygon[i];
        const Vec2 b = polygon[j];
        if ((a.y > centroid.y) != (b.y > centroid.y)) xs.push_back(a.x + (centroid.y - a.y) * (b.x - a.x) / (b.y - a.y));
    }
    std::sort(xs.begin(), xs.end());
    Vec2 best = polygon.front();
    double widest = -1.0;
    for (std::size_t k = 0; k + 1 < xs.size(); k += 2) {
        if (xs[k + 1] - xs[k] > widest) {
            widest = xs[k + 1] - xs[k];
            best = {(xs[k] + xs[k + 1]) / 2, centroid.y};
        }
    }
    return best;
}

}  // namespace

std::vector<std::byte> beaconsChunk(const Building& building) {
    SectionedPayloadWriter payload;
    ByteWriter records;
    for (const Beacon& beacon : building.beacons) {
        payload.putString(records, beacon.id);
        payload.putString(records, beacon.uuid);
        payload.putString(records, beacon.mac);
        records.put(std::int32_t{beacon.major.value_or(-1)});
        records.put(std::int32_t{beacon.minor.value_or(-1)});
        records.put(floorIndexOf(building, beacon.floor));
        records.put(std::uint16_t{0});
        records.put(std::uint32_t{0});
        records.put(beacon.position.x);
        records.put(beacon.position.y);
        records.put(beacon.position.z + elevationOf(building, beacon.floor));
        records.put(beacon.txPower);
        records.put(2.0);  // free-space path-loss exponent: the source format has no per-beacon value
    }
    payload.addSection(static_cast<std::uint32_t>(building.beacons.size()), sizeof(rt::BeaconRecord), records);
    return payload.finish();
}

std::vector<std::byte> placesChunk(const Building& building) {
    SectionedPayloadWriter payload;
    ByteWriter records;
    ByteWriter points;
    std::uint32_t placeCount = 0;
    std::uint32_t pointCount = 0;
    auto place = [&](const std::string& id, const std::string& name, const std::string& category, std::uint16_t floor, bool isRoom,
                     bool walkable, bool restricted, Vec2 at, double z, const std::vector<Vec2>& outline) {
        payload.putString(records, id);
        payload.putString(records, name);
        payload.putString(records, category);
        records.put(floor);
        records.put(static_cast<std::uint8_t>(isRoom ? 1 : 0));
        records.put(static_cast<std::uint8_t>((walkable ? rt::kPlaceWalkable : 0) | (restricted ? rt::kPlaceRestricted : 0)));
        records.put(pointCount);
        records.put(static_cast<std::uint32_t>(outline.size()));
        records.put(std::uint32_t{0});
        records.put(at.x);
        records.put(at.y);
        records.put(z);
        for (const Vec2& p : outline) {
            points.put(static_cast<float>(p.x));
            points.put(static_cast<float>(p.y));
        }
        pointCount += static_cast<std::uint32_t>(outline.size());
        ++placeCount;
    };
    for (std::size_t f = 0; f < building.floors.size(); ++f) {
        const Floor& floor = building.floors[f];
        const auto index = static_cast<std::uint16_t>(f);
        for (const Room& room : floor.rooms)
            place(room.id, room.name, room.category, index, true, room.walkable, room.access.restricted, labelPoint(room.points),
                  floor.elevation, room.points);
        for (const PointOfInterest& poi : floor.pois)
            place(poi.id, poi.name, poi.category, index, false, true, poi.access.restricted, poi.position, floor.elevation, {});
    }
    payload.addSection(placeCount, sizeof(rt::PlaceRecord), records);
    payload.addSection(pointCount, sizeof(rt::PointRecord), points);
    return payload.finish();
}

}  // namespace libfloor
