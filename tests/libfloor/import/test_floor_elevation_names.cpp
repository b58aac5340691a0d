// SPDX-License-Identifier: GPL-3.0-or-later
#include "ilc_floor_elevation.hpp"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

namespace libfloor {
namespace {

TEST(FloorElevationNames, CommonFormsOfAStoreyName) {
    EXPECT_EQ(ilcFloorElevation("F1", 5.0), 0.0);
    EXPECT_EQ(ilcFloorElevation("f3", 5.0), 10.0);
    EXPECT_EQ(ilcFloorElevation("L2", 5.0), 5.0);
    EXPECT_EQ(ilcFloorElevation("2F", 4.0), 4.0);
    EXPECT_EQ(ilcFloorElevation("B2", 5.0), -10.0);
    EXPECT_EQ(ilcFloorElevation("1b", 5.0), -5.0);
    EXPECT_EQ(ilcFloorElevation("G", 5.0), 0.0);
    EXPECT_EQ(ilcFloorElevation("GF", 5.0), 0.0);
    for (const char* other : {"", "F", "F0", "F01", "F-1", "Mezzanine", "1", "FF", "B1F2"}) {
        EXPECT_EQ(ilcFloorElevation(other, 5.0), std::nullopt) << other;
    }
}

TEST(FloorElevationNames, FromTheOutlinesProperties) {
    using nlohmann::json;
    const auto from = [](const json& properties) { return ilcFloorElevationFromProperties(properties, 5.0); };
    // ILC counts floor_num from 1 at the ground floor, −1 for the first basement.
    EXPECT_EQ(from({{"floor_num", 1}})->elevation, 0.0);
    EXPECT_EQ(from({{"floor_num", 3}})->elevation, 10.0);
    EXPECT_EQ(from({{"floor_num", -1}})->elevation, -5.0);
    EXPECT_EQ(from({{"floor_num", -1}})->property, "floor_num");
    EXPECT_EQ(from({{"ordinal", 0}})->elevation, 0.0);  // IMDF ordinals: 0 is the ground floor
    EXPECT_EQ(from({{"level", 2}})->elevation, 10.0);
    EXPECT_EQ(from({{"floor", "F2"}})->elevation, 5.0);
    EXPECT_EQ(from({{"floor", "F2"}})->property, "floor");
    EXPECT_EQ(from({{"name", "B1"}})->elevation, -5.0);
    EXPECT_FALSE(from({{"floor_num", 0}, {"name", "Concourse"}}));
    EXPECT_FALSE(from({{"floor", true}}));
    EXPECT_FALSE(from(json::array()));
}

}  // namespace
}  // namespace libfloor
