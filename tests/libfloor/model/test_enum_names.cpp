// SPDX-License-Identifier: GPL-3.0-or-later
#include <libfloor/model/enum_names.hpp>

#include <gtest/gtest.h>

namespace libfloor {
namespace {

template <typename Enum>
void expectRoundTrip() {
    for (std::string_view name : enumNames<Enum>()) {
        auto value = enumFromString<Enum>(name);
        ASSERT_TRUE(value.has_value()) << name;
        EXPECT_EQ(toString(*value), name);
    }
    EXPECT_FALSE(enumFromString<Enum>("no-such-name").has_value());
}

TEST(EnumNames, EveryNameRoundTrips) {
    expectRoundTrip<PolygonRole>();
    expectRoundTrip<WallMaterial>();
    expectRoundTrip<WallKind>();
    expectRoundTrip<WallJoin>();
    expectRoundTrip<DoorKind>();
    expectRoundTrip<StairKind>();
    expectRoundTrip<EscalatorDirection>();
}

TEST(EnumNames, FileNamesAreKebabCase) {
    EXPECT_EQ(toString(WallMaterial::MetallizedGlass), "metallized-glass");
    EXPECT_EQ(toString(DoorKind::DoubleSwing), "double-swing");
    EXPECT_EQ(enumNames<WallMaterial>().size(), 8u);
}

}  // namespace
}  // namespace libfloor
