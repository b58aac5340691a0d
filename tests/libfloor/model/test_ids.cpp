// SPDX-License-Identifier: GPL-3.0-or-later
#include <libfloor/model/ids.hpp>

#include <gtest/gtest.h>

namespace libfloor {
namespace {

Building smallBuilding() {
    Building b;
    Floor f;
    f.id = "f1";
    Wall w;
    w.id = "wall-3";
    w.doors.push_back(Door{.id = "door-1"});
    f.walls.push_back(w);
    f.walls.push_back(Wall{.id = "wall-10"});
    f.rooms.push_back(Room{.id = "r1"});
    b.floors.push_back(f);
    b.accessPoints.push_back(AccessPoint{.id = "ap-1"});
    return b;
}

TEST(Ids, VisitsEveryElementWithItsPointer) {
    std::vector<std::pair<std::string, std::string>> seen;
    forEachElementId(smallBuilding(), [&](const std::string& id, const std::string& pointer) {
        seen.emplace_back(id, pointer);
    });
    const std::vector<std::pair<std::string, std::string>> expected{
        {"f1", "/floors/0"},
        {"wall-3", "/floors/0/walls/0"},
        {"door-1", "/floors/0/walls/0/doors/0"},
        {"wall-10", "/floors/0/walls/1"},
        {"r1", "/floors/0/rooms/0"},
        {"ap-1", "/accessPoints/0"},
    };
    EXPECT_EQ(seen, expected);
}

TEST(Ids, UniqueIdIsOneMoreThanTheLargestWithThatPrefix) {
    const Building b = smallBuilding();
    EXPECT_EQ(makeUniqueId(b, "wall"), "wall-11");
    EXPECT_EQ(makeUniqueId(b, "door"), "door-2");
    EXPECT_EQ(makeUniqueId(b, "stair"), "stair-1");
    // "ap-1x" style ids do not confuse the counter.
    Building c = b;
    c.accessPoints.push_back(AccessPoint{.id = "ap-7b"});
    EXPECT_EQ(makeUniqueId(c, "ap"), "ap-2");
}

TEST(Ids, PointerOfAnId) {
    const Building b = smallBuilding();
    EXPECT_EQ(jsonPointerOf(b, "door-1"), "/floors/0/walls/0/doors/0");
    EXPECT_EQ(jsonPointerOf(b, "nope"), "");
}

}  // namespace
}  // namespace libfloor
