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

SlabArea computeSlabArea(const Floor& floor, const std::string& floorPointer, const std::vector<Ring>& shafts) {
    SlabArea area;
    area.topZ = floor.elevation;
    area.bottomZ = floor.elevation - floor.slabThickness;
    if (!std::isfinite(floor.slabThickness) || floor.slabThickness <= 0.0 || !std::isfinite(floor.elevation)) {
        area.diagnostics.push_back({Severity::Warning, "slab-bad-thickness", floor.id, floorPointer + "/slabThickness", 0, 0,
                                    "floor '" + floor.id + "' has a slab thickness that is not positive (or no finite elevation); it gets no slab",
                                    "give the floor a positive slabThickness"});
        return area;
    }
    std::vector<Ring> adds;
    std::vector<Ring> removes = shafts;
    for (std::size_t i = 0; i < floor.polygons.size(); ++i) {
        const FloorPolygon& polygon = floor.polygons[i];
        Ring ring = cleanRing(polygon.points);
        if (ring.empty()) {
            area.diagnostics.push_back({Severity::Warning, "polygon-not-simple", polygon.id,
                                        floorPointer + "/polygons/" + std::to_string(i), 0, 0,
                                        "polygon '" + polygon.id + "' is not a simple polygon with area (or has non-finite points); it is left out of the slab",
                                        "remove the self-intersection or the repeated points"});
            continue;
        }
        (polygon.role == PolygonRole::Add ? adds : removes).push_back(std::move(ring));
    }
    if (!adds.empty()) {
        area.pieces = unionMinusPolygons(adds, removes);
    }
    return area;
}

MeshPart buildSlab(const Floor& floor, const SlabArea& area) {
    MeshPart part;
    part.floorId = floor.id;
    part.meshClass = MeshClass::Slab;
    part.elementId = floor.id;
    part.material = WallMaterial::Concrete;
    MeshBuilder mesh(part);
    for (const PolygonWithHoles& piece : area.pieces) {
        appendExtrusion(mesh, piece, area.bottomZ, area.topZ);
    }
    return part;
}

void appendExtrusion(MeshBuilder& mesh, const PolygonWithHoles& piece, double z0, double z1) {
    mesh.beginSolid();
    const PlanarTriangulation triangulation = triangulatePolygon(piece.outer, piece.holes);
    for (const auto& triangle : triangulation.triangles) {
        const Vec2 a = triangulation.points[triangle[0]];
        const Vec2 b = triangulation.points[triangle[1]];
        const Vec2 c = triangulation.points[triangle[2]];
        mesh.triangle({a.x, a.y, z1}, {b.x, b.y, z1}, {c.x, c.y, z1});
        mesh.triangle({a.x, a.y, z0}, {c.x, c.y, z0}, {b.x, b.y, z0});
    }
    auto sides = [&](const Ring& ring) {
        for (std::size_t i = 0; i < ring.size(); ++i) {
            mesh.verticalQuad(ring[i], ring[(i + 1) % ring.size()], z0, z1);
        }
    };
    sides(piece.outer);
    for (const Ring& hole : piece.holes) {
        sides(hole);
    }
}

double coveredArea(const SlabArea& area, const Ring& ring) {
    double covered = 0.0;
    for (const PolygonWithHoles& piece : area.pieces) {
        covered += intersectionArea(piece.outer, ring);
        for (const Ring& hole : piece.holes) {
            covered -= intersectionArea(hole, ring);
        }
    }
    return covered;
}

}  // namespace libfloor::detail
