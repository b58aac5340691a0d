// SPDX-License-Identifier: GPL-3.0-or-later
#include "geometry/elevator_mesh.hpp"

#include "geometry/mesh_builder.hpp"
#include "geometry/slab_mesh.hpp"
#include "geometry/triangulation.hpp"

#include <cmath>

namespace libfloor::detail {
namespace {

// Moves every edge inwards by `inset` (corners where the offset edges meet); empty when the
// result is not a simple polygon strictly inside the original.
Ring insetRing(const Ring& ring, double inset) {
    const std::size_t n = ring.size();
    Ring inner;
    for (std::size_t i = 0; i < n; ++i) {
        const Vec2 previous = ring[(i + n - 1) % n];
        const Vec2 current = ring[i];
        const Vec2 next = ring[(i + 1) % n];
        const Vec2 inDirection = normalized(current - previous);
        const Vec2 outDirection = normalized(next - current);
        auto corner = intersectLines(previous + perpendicularLeft(inDirection) * inset, inDirection,
                                     current + perpendicularLeft(outDirection) * inset, outDirection, 1e-6);
        inner.push_back(corner ? *corner : current + perpendicularLeft(outDirection) * inset);
    }
    if (!isSimplePolygon(inner) || signedArea(inner) <= 1e-6) {
        return {};
    }
    for (const Vec2& point : inner) {
        if (!isStrictlyInside(ring, point)) {
            return {};
        }
    }
    return inner;
}

// A prism over `ring` between z0 and z1; `inward` turns all faces around (for a cavity).
void appendPrism(MeshBuilder& mesh, const Ring& ring, double z0, double z1, bool inward) {
    const PlanarTriangulation triangulation = triangulatePolygon(ring);
    for (const auto& triangle : triangulation.triangles) {
        Vec2 a = triangulation.points[triangle[0]];
        Vec2 b = triangulation.points[triangle[1]];
        const Vec2 c = triangulation.points[triangle[2]];
        if (inward) {
            std::swap(a, b);
        }
        mesh.triangle({a.x, a.y, z1}, {b.x, b.y, z1}, {c.x, c.y, z1});
        mesh.triangle({a.x, a.y, z0}, {c.x, c.y, z0}, {b.x, b.y, z0});
    }
    for (std::size_t i = 0; i < ring.size(); ++i) {
        const Vec2 from = ring[i];
        const Vec2 to = ring[(i + 1) % ring.size()];
        if (inward) {
            mesh.verticalQuad(to, from, z0, z1);
        } else {
            mesh.verticalQuad(from, to, z0, z1);
        }
    }
}

}  // namespace

std::optional<ShaftSpan> shaftSpan(const Building& building, std::size_t elevatorIndex,
                                   std::vector<Diagnostic>& diagnostics) {
    const Elevator& elevator = building.elevators[elevatorIndex];
    const std::string pointer = "/elevators/" + std::to_string(elevatorIndex);
    ShaftSpan span;
    span.outline = cleanRing(elevator.shaft);
    if (span.outline.empty()) {
        diagnostics.push_back({Severity::Warning, "elevator-bad-shaft", elevator.id, pointer + "/shaft", 0, 0,
                               "the shaft of elevator '" + elevator.id + "' is not a simple polygon with area; it is left out of the 3D model",
                               "draw the shaft as a simple polygon"});
        return std::nullopt;
    }
    bool any = false;
    for (std::size_t i = 0; i < elevator.floors.size(); ++i) {
        const Floor* floor = findFloor(building, elevator.floors[i]);
        if (floor == nullptr) {
            diagnostics.push_back({Severity::Warning, "elevator-unknown-floor", elevator.id,
                                   pointer + "/floors/" + std::to_string(i), 0, 0,
                                   "elevator '" + elevator.id + "' stops at floor '" + elevator.floors[i] + "', which does not exist",
                                   "use the id of an existing floor"});
            continue;
        }
        if (!any || floor->elevation < span.bottomZ) {
            span.bottomZ = floor->elevation;
            span.lowestFloor = floor->id;
        }
        span.topZ = any ? std::max(span.topZ, floor->elevation + floor->height) : floor->elevation + floor->height;
        any = true;
    }
    if (!any || !(span.topZ > span.bottomZ)) {
        diagnostics.push_back({Severity::Warning, "elevator-no-floors", elevator.id, pointer + "/floors", 0, 0,
                               "elevator '" + elevator.id + "' serves no existing floor; it is left out of the 3D model",
                               "list the floors the elevator stops at"});
        return std::nullopt;
    }
    return span;
}

MeshPart buildElevatorShaft(const Elevator& elevator, const ShaftSpan& span, const GeometryOptions& options) {
    MeshPart part;
    part.floorId = span.lowestFloor;
    part.meshClass = MeshClass::Elevator;
    part.elementId = elevator.id;
    part.material = WallMaterial::Metal;
    MeshBuilder mesh(part);
    mesh.beginSolid();
    appendPrism(mesh, span.outline, span.bottomZ, span.topZ, false);
    const double wall = options.elevatorWallThickness;
    if (wall > 0.0 && span.topZ - span.bottomZ > 2.0 * wall) {
        const Ring cavity = insetRing(span.outline, wall);
        if (!cavity.empty()) {
            mesh.beginSolid();
            appendPrism(mesh, cavity, span.bottomZ + wall, span.topZ - wall, true);
        }
    }
    return part;
}

}  // namespace libfloor::detail
