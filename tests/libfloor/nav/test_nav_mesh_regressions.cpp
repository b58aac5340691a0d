// SPDX-License-Identifier: GPL-3.0-or-later
// Inputs that once crashed the navigation mesh's refinement (tests/data/regressions/README.md).
#include <libfloor/nav/nav_grid.hpp>
#include <libfloor/nav/nav_mesh.hpp>
#include <libfloor/nav/nav_mesh_svg.hpp>
#include <libfloor/validate/validate.hpp>

#include "nav_test_buildings.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace libfloor {
namespace {

double ringArea(const std::vector<Vec2>& ring) {
    double twice = 0.0;
    for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) twice += cross(ring[j], ring[i]);
    return std::abs(twice) / 2.0;
}

double surfaceArea(const WalkableSurface& surface) {
    double total = 0.0;
    for (const SurfaceRegion& region : surface.regions) {
        total += ringArea(region.area.outer);
        for (const auto& hole : region.area.holes) total -= ringArea(hole);
    }
    return total;
}

// The mesh of a building that validates: built, every triangle proper, covering the surface in
// plan (the triangles' own areas are 3D, larger on stairs) within `relativeAreaError`.
void expectSoundMesh(const Building& building, double relativeAreaError) {
    ASSERT_FALSE(hasErrors(validateBuilding(building)));
    const WalkableSurface surface = computeWalkableSurface(building);
    ASSERT_FALSE(hasErrors(surface.diagnostics));
    const NavMesh mesh = buildNavMesh(building, surface);
    EXPECT_FALSE(hasErrors(mesh.diagnostics));
    ASSERT_FALSE(mesh.triangles.empty());
    double meshArea = 0.0;
    for (const rt::NavTriangle& t : mesh.triangles) {
        EXPECT_TRUE(t.v[0] != t.v[1] && t.v[1] != t.v[2] && t.v[0] != t.v[2]);
        EXPECT_GT(t.area, 0.0f);
        std::vector<Vec2> corners;
        for (std::uint32_t v : t.v) corners.push_back({mesh.vertices[v].x, mesh.vertices[v].y});
        meshArea += ringArea(corners);
    }
    const double expected = surfaceArea(surface);
    EXPECT_NEAR(meshArea, expected, relativeAreaError * expected);
}

TEST(NavMeshRegressions, WallEndsMicrometresApartDoNotCrashTheRefinement) {
    // Snapping moves corners by at most 7 nm; the rest is the vertices' float coordinates.
    expectSoundMesh(test::loadSample("tests/data/regressions/nav-mesh-star-hole.floorplan.json"), 1e-6);
}

// Found by test_mutated_samples: the last quad of the office's stair stretched to y = 12 km, a
// 1.2 m wide sliver crossing the floor at a shallow angle.
TEST(NavMeshRegressions, StairStretchedAcrossTheFloorDoesNotCrashTheRefinement) {
    Building building = test::loadSample("samples/office/office-base.floorplan.json");
    ASSERT_EQ(building.stairs.size(), 1u);
    building.stairs[0].quads.back().end.y = 12000.0;
    // Float coordinates 12 km out are 1 mm apart: the area is only known to that.
    expectSoundMesh(building, 1e-3);
}

TEST(NavMeshRegressions, TwoFloorsOfOneIdAreRefusedNotMeshedIntoOneTriangulation) {
    // `mapcompiler info --nav` of this corpus file crashed in CGAL's mesher: both floors' regions
    // went into the first floor's triangulation, overlapping.
    const Building building = test::loadSample("tests/data/errors/duplicate-id--two-floors-named-alike.floorplan.json");
    ASSERT_EQ(building.floors.size(), 2u);
    ASSERT_EQ(building.floors[0].id, building.floors[1].id);
    const WalkableSurface surface = computeWalkableSurface(building);
    const NavMesh mesh = buildNavMesh(building, surface);
    ASSERT_EQ(mesh.diagnostics.size(), 1u);
    EXPECT_EQ(mesh.diagnostics[0].code, "navmesh-duplicate-floor");
    EXPECT_EQ(mesh.diagnostics[0].elementId, "f0");
    EXPECT_EQ(mesh.diagnostics[0].pointer, "/floors/1");
    EXPECT_TRUE(mesh.triangles.empty());
    EXPECT_FALSE(renderNavMeshSvg(mesh, "f0").empty());
    const NavGrid grid = buildNavGrid(building, surface);  // the grid keeps its floors apart by index
    EXPECT_FALSE(hasErrors(grid.diagnostics));
}

}  // namespace
}  // namespace libfloor
