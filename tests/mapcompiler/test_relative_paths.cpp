// SPDX-License-Identifier: GPL-3.0-or-later
#include "relative_paths.hpp"

#include <gtest/gtest.h>

using namespace libfloor;
using namespace libfloor::cli;

TEST(RelocatePath, MakesPathsRelativeToTheTargetDirectory) {
    EXPECT_EQ(relocatePath("F1/floor_image.png", "/data/site", "/data/out"), "../site/F1/floor_image.png");
    EXPECT_EQ(relocatePath("/data/site/F1/floor_image.png", "/elsewhere", "/data/site"), "F1/floor_image.png");
    EXPECT_EQ(relocatePath("./a/../b.png", "/x", "/x"), "b.png");
}

TEST(RelocateBackgrounds, KeepsBackgroundsPointingAtTheSameFile) {
    Building building;
    building.floors.resize(3);
    building.floors[0].background = FloorBackground{.path = "images/f0.png"};
    building.floors[1].background = FloorBackground{.path = "/abs/f1.png"};
    relocateBackgrounds(building, "/plans/office.floorplan.json", "/plans/copies/office.floorplan.json");
    EXPECT_EQ(building.floors[0].background->path, "../images/f0.png");
    EXPECT_EQ(building.floors[1].background->path, "/abs/f1.png");
    EXPECT_FALSE(building.floors[2].background.has_value());
}

TEST(RelocateBackgrounds, LeavesPathsAloneInTheSameDirectory) {
    Building building;
    building.floors.resize(1);
    building.floors[0].background = FloorBackground{.path = "./odd/../spelling.png"};
    relocateBackgrounds(building, "/plans/a.floorplan.json", "/plans/b.floorplan.json");
    EXPECT_EQ(building.floors[0].background->path, "./odd/../spelling.png");
}
