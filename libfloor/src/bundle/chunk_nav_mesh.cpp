// SPDX-License-Identifier: GPL-3.0-or-later
#include "bundle_chunks.hpp"
#include "sectioned_payload_writer.hpp"

#include <map>

namespace libfloor {

namespace {

rt::NavElementKind stairKind(StairKind kind) {
    switch (kind) {
    case StairKind::Stair: return rt::NavElementKind::Stair;
    case StairKind::Escalator: return rt::NavElementKind::Escalator;
    case StairKind::Ramp: return rt::NavElementKind::Ramp;
    }
    return rt::NavElementKind::Other;
}

}  // namespace

std::vector<rt::NavElement> navElementsOf(const Building& building, const NavMesh& mesh) {
    std::map<std::string, rt::NavElement, std::less<>> known;
    auto add = [&](const std::string& id, rt::NavElementKind kind, bool restricted, float doorWidth = 0.0f) {
        known.emplace(id, rt::NavElement{.id = id, .kind = kind, .doorWidth = doorWidth, .restricted = restricted});
    };
    for (const Floor& floor : building.floors) {
        add(floor.id, rt::NavElementKind::Floor, false);
        for (const FloorPolygon& polygon : floor.polygons)
            add(polygon.id, polygon.outdoor ? rt::NavElementKind::Outdoor : rt::NavElementKind::Floor, false);
        for (const Room& room : floor.rooms) add(room.id, rt::NavElementKind::Room, room.access.restricted);
        for (const Wall& wall : floor.walls)
            for (const Door& door : wall.doors)
                add(door.id, rt::NavElementKind::Door, door.access.restricted, static_cast<float>(door.width));
    }
    for (const Stair& stair : building.stairs) {
        add(stair.id, stairKind(stair.kind), stair.access.restricted);
        if (stair.kind == StairKind::Escalator && stair.direction != EscalatorDirection::Reversible)
            known[stair.id].oneWay = stair.direction == EscalatorDirection::Up ? 1 : 2;
    }
    for (const Elevator& elevator : building.elevators) add(elevator.id, rt::NavElementKind::Elevator, elevator.access.restricted);

    std::vector<rt::NavElement> elements;
    elements.reserve(mesh.elementIds.size());
    for (const std::string& id : mesh.elementIds) {
        const auto found = known.find(id);
        elements.push_back(found != known.end() ? found->second : rt::NavElement{.id = id});
    }
    return elements;
}

std::vector<std::byte> navMeshChunk(const NavMesh& mesh, const std::vector<rt::NavElement>& elements) {
    SectionedPayloadWriter payload;
    ByteWriter header;
    header.put(static_cast<std::uint16_t>(mesh.floorIds.size()));
    header.put(std::uint16_t{0});
    header.put(std::uint32_t{0});
    payload.addSection(1, sizeof(rt::NavMeshHeaderRecord), header);

    ByteWriter vertices;
    for (const rt::NavVertex& v : mesh.vertices) {
        vertices.put(v.x);
        vertices.put(v.y);
        vertices.put(v.z);
    }
    payload.addSection(static_cast<std::uint32_t>(mesh.vertices.size()), sizeof(rt::NavVertex), vertices);

    ByteWriter triangles;
    for (const rt::NavTriangle& t : mesh.triangles) {
        for (std::uint32_t v : t.v) triangles.put(v);
        for (std::int32_t n : t.neighbour) triangles.put(n);
        triangles.put(t.floor);
        triangles.put(t.surfaceClass);
        triangles.put(t.flags);
        triangles.put(t.element);
        triangles.put(t.area);
    }
    payload.addSection(static_cast<std::uint32_t>(mesh.triangles.size()), sizeof(rt::NavTriangle), triangles);

    ByteWriter stops;
    for (const rt::NavElevatorStop& s : mesh.elevatorStops) {
        stops.put(s.element);
        stops.put(s.floor);
        stops.put(s.order);
        stops.put(s.firstCabin);
        stops.put(s.cabinCount);
    }
    payload.addSection(static_cast<std::uint32_t>(mesh.elevatorStops.size()), sizeof(rt::NavElevatorStop), stops);

    ByteWriter cabins;
    for (std::uint32_t c : mesh.cabinTriangles) cabins.put(c);
    payload.addSection(static_cast<std::uint32_t>(mesh.cabinTriangles.size()), sizeof(std::uint32_t), cabins);

    ByteWriter records;
    for (const rt::NavElement& e : elements) {
        payload.putString(records, e.id);
        records.put(static_cast<std::uint8_t>(e.kind));
        const unsigned oneWay = e.oneWay == 1 ? rt::kNavElementUpOnly : e.oneWay == 2 ? rt::kNavElementDownOnly : 0u;
        records.put(static_cast<std::uint8_t>((e.restricted ? rt::kNavElementRestricted : 0u) | oneWay));
        records.put(std::uint16_t{0});
        records.put(e.doorWidth);
    }
    payload.addSection(static_cast<std::uint32_t>(elements.size()), sizeof(rt::NavElementRecord), records);
    return payload.finish();
}

}  // namespace libfloor
