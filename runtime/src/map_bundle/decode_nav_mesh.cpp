// SPDX-License-Identifier: Apache-2.0
#include "map_bundle/chunk_decoders.hpp"

namespace libfloor::rt::detail {

namespace {

DecodeResult bad(const std::string& what) { return decodeFailure(Status::InconsistentIndices, what); }

}  // namespace

DecodeResult decodeNavMesh(std::span<const std::byte> payload, std::size_t floorCount, NavMeshView& mesh,
                           std::vector<NavElement>& elements) {
    SectionedPayload p;
    if (auto r = p.open(payload, 7); !r.ok()) return r;
    std::vector<NavMeshHeaderRecord> header;
    NavMeshView view;
    std::vector<NavElementRecord> elementRecords;
    if (auto r = p.records(0, "mesh header", header); !r.ok()) return r;
    if (auto r = p.inPlace(1, "vertices", view.vertices); !r.ok()) return r;
    if (auto r = p.inPlace(2, "triangles", view.triangles); !r.ok()) return r;
    if (auto r = p.inPlace(3, "elevator stops", view.elevatorStops); !r.ok()) return r;
    if (auto r = p.inPlace(4, "cabin triangles", view.cabinTriangles); !r.ok()) return r;
    if (auto r = p.records(5, "elements", elementRecords); !r.ok()) return r;
    if (header.size() != 1) return bad(std::to_string(header.size()) + " mesh header records, expected 1");
    view.floorCount = header.front().floorCount;
    if (view.floorCount != floorCount)
        return bad("mesh has " + std::to_string(view.floorCount) + " floors, the metadata " + std::to_string(floorCount));

    for (std::size_t i = 0; i < view.vertices.size(); ++i) {
        const NavVertex& v = view.vertices[i];
        if (!allFinite({v.x, v.y, v.z})) return bad("vertex " + std::to_string(i) + " is not finite");
    }
    const std::size_t vertexCount = view.vertices.size();
    const std::size_t triangleCount = view.triangles.size();
    for (std::size_t t = 0; t < triangleCount; ++t) {
        const NavTriangle& tri = view.triangles[t];
        const std::string name = "triangle " + std::to_string(t);
        for (int k = 0; k < 3; ++k) {
            if (tri.v[k] >= vertexCount)
                return bad(name + ": vertex index " + std::to_string(tri.v[k]) + " >= vertex count " + std::to_string(vertexCount));
            const std::int32_t n = tri.neighbour[k];
            if (n < kNavNoNeighbour || (n >= 0 && static_cast<std::size_t>(n) >= triangleCount))
                return bad(name + ": neighbour " + std::to_string(n) + " out of range (" + std::to_string(triangleCount) + " triangles)");
        }
        if (tri.floor >= floorCount) return bad(name + ": floor index " + std::to_string(tri.floor) + " >= " + std::to_string(floorCount));
        if (tri.surfaceClass >= kNavSurfaceClassCount) return bad(name + ": unknown surface class " + std::to_string(tri.surfaceClass));
        if (tri.element >= elementRecords.size())
            return bad(name + ": element " + std::to_string(tri.element) + " >= element count " + std::to_string(elementRecords.size()));
        if (!std::isfinite(tri.area) || tri.area < 0.0f) return bad(name + ": area is not a finite non-negative number");
    }
    for (std::size_t s = 0; s < view.elevatorStops.size(); ++s) {
        const NavElevatorStop& stop = view.elevatorStops[s];
        const std::string name = "elevator stop " + std::to_string(s);
        if (stop.element >= elementRecords.size()) return bad(name + ": element " + std::to_string(stop.element) + " out of range");
        if (stop.floor >= floorCount) return bad(name + ": floor index " + std::to_string(stop.floor) + " out of range");
        if (stop.firstCabin > view.cabinTriangles.size() || stop.cabinCount > view.cabinTriangles.size() - stop.firstCabin)
            return bad(name + ": cabin triangles [" + std::to_string(stop.firstCabin) + ", +" + std::to_string(stop.cabinCount) +
                       ") outside the " + std::to_string(view.cabinTriangles.size()) + " cabin entries");
        if (s > 0) {
            const NavElevatorStop& previous = view.elevatorStops[s - 1];
            if (previous.element > stop.element || (previous.element == stop.element && previous.order >= stop.order))
                return bad(name + ": stops are not sorted by elevator and order");
        }
    }
    for (std::size_t c = 0; c < view.cabinTriangles.size(); ++c)
        if (view.cabinTriangles[c] >= triangleCount)
            return bad("cabin entry " + std::to_string(c) + ": triangle " + std::to_string(view.cabinTriangles[c]) + " out of range");

    std::vector<NavElement> result(elementRecords.size());
    for (std::size_t e = 0; e < elementRecords.size(); ++e) {
        const NavElementRecord& rec = elementRecords[e];
        const std::string name = "element " + std::to_string(e);
        if (auto r = p.readString(rec.id, name + " id", result[e].id); !r.ok()) return r;
        const bool knownKind = rec.kind <= static_cast<std::uint8_t>(NavElementKind::Outdoor) ||
                               rec.kind == static_cast<std::uint8_t>(NavElementKind::Other);
        if (!knownKind) return bad(name + ": unknown kind " + std::to_string(rec.kind));
        if (!std::isfinite(rec.doorWidth) || rec.doorWidth < 0.0f) return bad(name + ": door width is not a finite non-negative number");
        result[e].kind = static_cast<NavElementKind>(rec.kind);
        result[e].doorWidth = rec.doorWidth;
        result[e].restricted = (rec.flags & kNavElementRestricted) != 0;
        const bool upOnly = (rec.flags & kNavElementUpOnly) != 0, downOnly = (rec.flags & kNavElementDownOnly) != 0;
        if (upOnly && downOnly) return bad(name + ": an escalator cannot run only up and only down");
        result[e].oneWay = upOnly ? 1 : downOnly ? 2 : 0;
    }
    mesh = view;
    elements = std::move(result);
    return {};
}

}  // namespace libfloor::rt::detail
