// SPDX-License-Identifier: GPL-3.0-or-later
#include "geometry/slab_mesh.hpp"

#include "geometry/mesh_builder.hpp"
#include "geometry/polygon_booleans.hpp"
#include "geometry/triangulation.hpp"

#include <algorithm>
#include <cmath>

namespace libfloor::detail {

Ring cleanRing(const std::vector<Vec2>& points) {
    Ring ring = withoutDuplicatePoints(points, 1e-9);
    if (ring.size() < 3 || !isSimplePolygon(ring) || std::abs(signedArea(ring)) < kSliverArea) {
        return {};
    }
    if (signedArea(ring) < 0.0) {
        std::reverse(ring.begin(), ring.end());
    }
    return ring;
}

MeshPart buildSlab(const Floor& floor, const std::string& floorPointer, const std::vector<Ring>& shafts,
                   std::vector<Diagnostic>& diagnostics) {
    MeshPart part;
    part.floorId = floor.id;
    part.meshClass = MeshClass::Slab;
    part.elementId = floor.id;
    part.material = WallMaterial::Concrete;
    if (!std::isfinite(floor.slabThickness) || floor.slabThickness <= 0.0 || !std::isfinite(floor.elevation)) {
        diagnostics.push_back({Severity::Warning, "slab-bad-thickness", floor.id, floorPointer + "/slabThickness", 0, 0,
                               "floor '" + floor.id + "' has a slab thickness that is not positive (or no finite elevation); it gets no slab",
                               "give the floor a positive slabThickness"});
        return part;
    }
    std::vector<Ring> adds;
    std::vector<Ring> removes = shafts;
    for (std::size_t i = 0; i < floor.polygons.size(); ++i) {
        const FloorPolygon& polygon = floor.polygons[i];
        Ring ring = cleanRing(polygon.points);
        if (ring.empty()) {
            diagnostics.push_back({Severity::Warning, "polygon-not-simple", polygon.id,
                                   floorPointer + "/polygons/" + std::to_string(i), 0, 0,
                                   "polygon '" + polygon.id + "' is not a simple polygon with area (or has non-finite points); it is left out of the slab",
                                   "remove the self-intersection or the repeated points"});
            continue;
        }
        (polygon.role == PolygonRole::Add ? adds : removes).push_back(std::move(ring));
    }
    if (adds.empty()) {
        return part;
    }
    const double top = floor.elevation;
    const double bottom = floor.elevation - floor.slabThickness;
    MeshBuilder mesh(part);
    for (const PolygonWithHoles& piece : unionMinusPolygons(adds, removes)) {
        mesh.beginSolid();
        const PlanarTriangulation triangulation = triangulatePolygon(piece.outer, piece.holes);
        for (const auto& triangle : triangulation.triangles) {
            const Vec2 a = triangulation.points[triangle[0]];
            const Vec2 b = triangulation.points[triangle[1]];
            const Vec2 c = triangulation.points[triangle[2]];
            mesh.triangle({a.x, a.y, top}, {b.x, b.y, top}, {c.x, c.y, top});
            mesh.triangle({a.x, a.y, bottom}, {c.x, c.y, bottom}, {b.x, b.y, bottom});
        }
        auto sides = [&](const Ring& ring) {
            for (std::size_t i = 0; i < ring.size(); ++i) {
                mesh.verticalQuad(ring[i], ring[(i + 1) % ring.size()], bottom, top);
            }
        };
        sides(piece.outer);
        for (const Ring& hole : piece.holes) {
            sides(hole);
        }
    }
    return part;
}

}  // namespace libfloor::detail
