// SPDX-License-Identifier: Apache-2.0
// Point location, moves and sampling on a hand-made mesh: two 2 m x 1 m strips side by side,
// joined only at x in [0, 1] (the rest of the line y = 1 is a wall between them).
#include <libfloor_rt/nav_mesh_locator.hpp>
#include <libfloor_rt/nav_mesh_sampler.hpp>

#include <gtest/gtest.h>

#include <vector>

namespace libfloor::rt {
namespace {

struct HandMesh {
    std::vector<NavVertex> vertices{
        {0, 0, 0}, {1, 0, 0}, {2, 0, 0},   // 0 1 2
        {0, 1, 0}, {1, 1, 0}, {2, 1, 0},   // 3 4 5  (lower strip top)
        {2, 1, 0},                          // 6: same place as 5 but the upper strip's own (wall)
        {0, 2, 0}, {1, 2, 0}, {2, 2, 0}};  // 7 8 9
    std::vector<NavTriangle> triangles;
    NavMeshView view() const { return {1, vertices, triangles, {}, {}}; }
};

NavTriangle tri(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::int32_t n0, std::int32_t n1, std::int32_t n2) {
    NavTriangle t;
    t.v[0] = a;
    t.v[1] = b;
    t.v[2] = c;
    t.neighbour[0] = n0;
    t.neighbour[1] = n1;
    t.neighbour[2] = n2;
    t.area = 0.5f;
    return t;
}

HandMesh makeMesh() {
    HandMesh m;
    // Lower strip: 0 (0,1,4) 1 (0,4,3) 2 (1,2,5) 3 (1,5,4)
    m.triangles.push_back(tri(0, 1, 4, -1, 3, 1));
    m.triangles.push_back(tri(0, 4, 3, 0, 4, -1));   // edge 4-3 joins the upper strip
    m.triangles.push_back(tri(1, 2, 5, -1, -1, 3));
    m.triangles.push_back(tri(1, 5, 4, 2, -1, 0));   // edge 5-4 is the wall
    // Upper strip: 4 (3,4,8) 5 (3,8,7) 6 (4,6,9) 7 (4,9,8)
    m.triangles.push_back(tri(3, 4, 8, 1, 7, 5));
    m.triangles.push_back(tri(3, 8, 7, 4, -1, -1));
    m.triangles.push_back(tri(4, 6, 9, -1, -1, 7));
    m.triangles.push_back(tri(4, 9, 8, 6, -1, 4));
    return m;
}

TEST(NavMeshLocator, LocatesFromScratchAndFromACache) {
    const HandMesh m = makeMesh();
    NavMeshLocator locator(m.view(), 0.5);
    const auto a = locator.locate({1.6, 0.3, 0.0});
    ASSERT_TRUE(a);
    EXPECT_EQ(a->triangle, 2u);
    EXPECT_FALSE(locator.locate({5.0, 5.0, 0.0}));
    EXPECT_FALSE(locator.locate({1.6, 0.3, 3.0}));  // no surface at that height
    const auto b = locator.locateNear({1.8, 1.3, 0.0}, 0, 3.0);
    ASSERT_TRUE(b);
    EXPECT_EQ(b->triangle, 6u);
    EXPECT_FALSE(locator.locateNear({1.8, 1.3, 0.0}, 0, 0.1));  // outside the search radius
}

TEST(NavMeshLocator, MoveCrossesSharedEdgesOnlyNotWalls) {
    const HandMesh m = makeMesh();
    NavMeshLocator locator(m.view());
    const MoveResult open = locator.moveOnMesh({0.4, 0.5, 0}, 1, 0.5, 1.5);
    EXPECT_EQ(open.outcome, MoveOutcome::Reached);
    EXPECT_TRUE(open.location.triangle == 4u || open.location.triangle == 5u);
    const MoveResult wall = locator.moveOnMesh({1.6, 0.5, 0}, 2, 1.6, 1.5);
    EXPECT_EQ(wall.outcome, MoveOutcome::Blocked);
    EXPECT_EQ(wall.location.triangle, 2u);
    const MoveResult offMesh = locator.moveOnMesh({1.6, 0.5, 0}, 2, 2.5, 0.5);
    EXPECT_EQ(offMesh.outcome, MoveOutcome::Blocked);
}

TEST(NavMeshSampler, ReflectsInsteadOfRejecting) {
    const HandMesh m = makeMesh();
    const NavLocation inside = samplePointOnTriangle(m.view(), 0, 0.9, 0.8);  // u + v > 1
    NavMeshLocator locator(m.view());
    EXPECT_TRUE(locator.contains(0, inside.position.x, inside.position.y));
    EXPECT_NEAR(inside.barycentric[1], 0.1, 1e-12);
    EXPECT_NEAR(inside.barycentric[2], 0.2, 1e-12);
    const std::vector<std::uint32_t> candidates{2, 3};
    EXPECT_EQ(pickTriangleByArea(m.view(), candidates, 0.25), 2u);
    EXPECT_EQ(pickTriangleByArea(m.view(), candidates, 0.75), 3u);
    NavMeshSampler sampler(m.view());
    EXPECT_NEAR(sampler.totalArea(), 4.0, 1e-9);
    EXPECT_EQ(sampler.sample(0.99, 0.2, 0.2).triangle, 7u);
}

}  // namespace
}  // namespace libfloor::rt
