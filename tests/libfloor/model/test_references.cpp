// SPDX-License-Identifier: GPL-3.0-or-later
#include <libfloor/model/references.hpp>

#include <gtest/gtest.h>

namespace libfloor {
namespace {

ReferenceWalk lWalk() {
    ReferenceWalk walk;
    walk.id = "walk-1";
    walk.floor = "F1";
    walk.phoneHeight = 1.1;
    walk.waypoints = {{1000, {0, 0}}, {3000, {10, 0}}, {4000, {10, 5}}};
    return walk;
}

TEST(References, InterpolatesLinearlyInTime) {
    const ReferenceWalk walk = lWalk();
    EXPECT_EQ(interpolateWalk(walk, 1000), (Vec2{0, 0}));
    EXPECT_EQ(interpolateWalk(walk, 2000), (Vec2{5, 0}));
    EXPECT_EQ(interpolateWalk(walk, 3000), (Vec2{10, 0}));
    EXPECT_EQ(interpolateWalk(walk, 3500), (Vec2{10, 2.5}));
    EXPECT_EQ(interpolateWalk(walk, 4000), (Vec2{10, 5}));
    EXPECT_FALSE(interpolateWalk(walk, 999).has_value());
    EXPECT_FALSE(interpolateWalk(walk, 4001).has_value());
    EXPECT_FALSE(interpolateWalk(ReferenceWalk{}, 0).has_value());
}

TEST(References, CollectsStaticAndWalkScans) {
    Building b;
    ReferenceMeasurement ref;
    ref.id = "ref-1";
    ref.floor = "F2";
    ref.position = {1, 2, 1.2};
    ref.scans = {WifiScan{5, {{"aa:bb:cc:dd:ee:ff", -60, 2412}}}, WifiScan{6, {}}};
    b.references.push_back(ref);
    ReferenceWalk walk = lWalk();
    walk.scans = {WifiScan{500, {}}, WifiScan{2000, {{"aa:bb:cc:dd:ee:01", -70, 5180}}}, WifiScan{9000, {}}};
    b.walks.push_back(walk);

    const auto samples = collectReferenceSamples(b);
    ASSERT_EQ(samples.size(), 3u);
    EXPECT_EQ(samples[0].sourceId, "ref-1");
    EXPECT_EQ(samples[0].readings.size(), 1u);
    EXPECT_EQ(samples[1].timeMs, 6);
    EXPECT_EQ(samples[2].sourceId, "walk-1");
    EXPECT_EQ(samples[2].floor, "F1");
    EXPECT_EQ(samples[2].position, (Vec3{5, 0, 1.1}));  // scans outside the waypoints are dropped
}

}  // namespace
}  // namespace libfloor
