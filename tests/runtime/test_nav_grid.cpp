// SPDX-License-Identifier: Apache-2.0
// The runtime's navigation grid records on a hand-written payload: lookup, neighbours, the
// Algorithm 1 helpers, and refusal of damaged payloads.

#include <libfloor_rt/nav_grid.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <cstring>
#include <vector>

namespace libfloor::rt {
namespace {

// A 2 x 2 patch at gs = 20 cm with origin (1.0 m, 2.0 m): three floor vertices at z = 0 and, above
// (0, 0), a stair vertex at z = 2.345 m (unrounded). Edges: a square 0-1-3 plus 0-3 diagonal, and
// the stair vertex 2 joined to 1.
struct Patch {
    std::vector<std::uint64_t> storage;
    std::size_t size = 0;

    Patch() {
        NavGridHeader h{};
        h.originXCm = 100;
        h.originYCm = 200;
        h.spacingCm = 20;
        h.floorCount = 1;
        h.verticalSpacing = 0.05f;
        h.vertexCount = 4;
        h.rowCount = 2;
        h.columnCount = 2;
        h.importanceSigma = 0.5f;
        h.importanceFloor = 0.01f;
        // Row 0: (0,0) z0 [v0], (0,0) z2.345 [v1 stair], (1,0) [v2]; row 1: (0,1) [v3].
        std::vector<NavGridVertex> v(4);
        v[0] = {0, 0, 0.0f, 0, 30000, 0, 2, 0, 0, 0};
        v[1] = {0, 0, 2.345f, 2, 65535, 0, 1, static_cast<std::uint8_t>(NavSurfaceClass::Stair), 0, 0};
        v[2] = {20, 0, 0.0f, 3, 40000, kNavExterior, 2, 0, 0, 0};
        v[3] = {0, 20, 0.0f, 5, 1000, kNavDoor, 1, static_cast<std::uint8_t>(NavSurfaceClass::Door), 0, 0};
        const std::vector<std::uint32_t> neighbours{2, 3, 2, 0, 1, 0};
        const std::vector<std::uint32_t> rows{0, 3, 4};
        h.neighbourCount = static_cast<std::uint32_t>(neighbours.size());
        h.vertexOffset = 64;
        h.neighbourOffset = 64 + 4 * 20;  // 144, a multiple of 8
        h.rowOffset = h.neighbourOffset + 24;
        size = h.rowOffset + 12;
        storage.assign((size + 7) / 8, 0);
        auto* bytes = reinterpret_cast<unsigned char*>(storage.data());
        std::memcpy(bytes, &h, sizeof h);
        std::memcpy(bytes + h.vertexOffset, v.data(), v.size() * sizeof(NavGridVertex));
        std::memcpy(bytes + h.neighbourOffset, neighbours.data(), neighbours.size() * 4);
        std::memcpy(bytes + h.rowOffset, rows.data(), rows.size() * 4);
    }
    std::span<const std::byte> bytes() const { return {reinterpret_cast<const std::byte*>(storage.data()), size}; }
    std::byte* mutableBytes() { return reinterpret_cast<std::byte*>(storage.data()); }
};

TEST(RuntimeNavGrid, ParsesInPlaceAndLooksUpPositions) {
    const Patch patch;
    NavGridView view;
    ASSERT_EQ(parseNavGrid(patch.bytes(), view), Status::Ok);
    EXPECT_EQ(static_cast<const void*>(view.vertices.data()), static_cast<const void*>(patch.bytes().data() + 64));
    EXPECT_EQ(view.findVertex(1.0, 2.0, 0.0), 0u);
    EXPECT_EQ(view.findVertex(1.09, 2.09, 0.1), 0u);      // within gs/2
    EXPECT_EQ(view.findVertex(0.91, 1.91, 0.0), 0u);
    EXPECT_EQ(view.findVertex(1.0, 2.0, 2.3), 1u);        // the stair above, nearest in z
    EXPECT_EQ(view.findVertex(1.11, 2.0, 0.0), 2u);
    EXPECT_EQ(view.findVertex(1.0, 2.2, 0.0), 3u);
    EXPECT_EQ(view.findVertex(1.2, 2.2, 0.0), kNoVertex);  // no vertex at that grid point
    EXPECT_EQ(view.findVertex(1.0, 2.0, 1.2, 0.5), kNoVertex);
    EXPECT_EQ(view.findVertex(-100.0, 2.0, 0.0), kNoVertex);
    EXPECT_EQ(view.findVertex(std::nan(""), 2.0, 0.0), kNoVertex);
    EXPECT_EQ(view.findVertex(1e300, 2.0, 0.0), kNoVertex);
    const NavPoint stair = view.position(1);
    EXPECT_DOUBLE_EQ(stair.x, 1.0);
    EXPECT_DOUBLE_EQ(stair.y, 2.0);
    EXPECT_FLOAT_EQ(static_cast<float>(stair.z), 2.345f);
    EXPECT_EQ(view.column(0, 0).size(), 2u);
    EXPECT_EQ(view.column(1, 1).size(), 0u);
    EXPECT_EQ(view.column(5, 0).size(), 0u);
}

TEST(RuntimeNavGrid, NeighboursAndWalkHelpers) {
    const Patch patch;
    NavGridView view;
    ASSERT_EQ(parseNavGrid(patch.bytes(), view), Status::Ok);
    const auto n0 = view.neighboursOf(0);
    ASSERT_EQ(n0.size(), 2u);
    EXPECT_EQ(n0[0], 2u);
    EXPECT_EQ(n0[1], 3u);
    EXPECT_NEAR(view.edgeLength(0, 2), 0.2, 1e-12);
    EXPECT_NEAR(view.edgeHeading(0, 3), std::acos(0.0), 1e-12);
    EXPECT_NEAR(view.edgeLength(1, 2), std::sqrt(0.04 + 2.345f * 2.345f), 1e-6);
    EXPECT_TRUE(view.isStairEdge(1, 2));
    EXPECT_FALSE(view.isStairEdge(0, 2));
    EXPECT_NEAR(view.importance(3), 1000.0 / 65535.0, 1e-12);
    EXPECT_EQ(view.surfaceClass(3), NavSurfaceClass::Door);
}

TEST(RuntimeNavGrid, RefusesDamagedPayloads) {
    NavGridView view;
    {
        Patch patch;
        EXPECT_EQ(parseNavGrid(patch.bytes().first(40), view), Status::Truncated);
        EXPECT_EQ(parseNavGrid(patch.bytes().first(patch.size - 4), view), Status::Truncated);
        EXPECT_EQ(parseNavGrid(patch.bytes().subspan(4), view), Status::Misaligned);
    }
    {
        Patch patch;  // a neighbour index out of range
        const std::uint32_t bad = 9;
        std::memcpy(patch.mutableBytes() + 144, &bad, 4);
        EXPECT_EQ(parseNavGrid(patch.bytes(), view), Status::InconsistentIndices);
        EXPECT_TRUE(view.vertices.empty());
    }
    {
        Patch patch;  // an edge one way only: 0 -> 2 replaced by 0 -> 1
        const std::uint32_t oneWay = 1;
        std::memcpy(patch.mutableBytes() + 144, &oneWay, 4);
        EXPECT_EQ(parseNavGrid(patch.bytes(), view), Status::InconsistentIndices);
    }
    {
        Patch patch;  // rows out of order
        const std::uint32_t rows[3] = {0, 4, 3};
        std::memcpy(patch.mutableBytes() + 144 + 24, rows, sizeof rows);
        EXPECT_EQ(parseNavGrid(patch.bytes(), view), Status::InconsistentIndices);
    }
    {
        Patch patch;  // an array offset off the 8-byte grid
        const std::uint32_t offset = 66;
        std::memcpy(patch.mutableBytes() + offsetof(NavGridHeader, vertexOffset), &offset, 4);
        EXPECT_EQ(parseNavGrid(patch.bytes(), view), Status::Truncated);
    }
}

}  // namespace
}  // namespace libfloor::rt
