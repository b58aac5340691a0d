// SPDX-License-Identifier: GPL-3.0-or-later
// The property tables: every property of every kind reads back what it shows.

#include "core/element_properties.hpp"
#include "core/element_store.hpp"

#include <gtest/gtest.h>

using namespace libfloor;
using namespace libfloor::editor;

namespace {

TEST(ElementProperties, EveryPropertyRoundTripsThroughItsText) {
    for (ElementKind kind : allElementKinds()) {
        ElementValue value = defaultElement(kind);
        setId(value, "x-1");
        const auto properties = elementProperties(kind);
        ASSERT_FALSE(properties.empty()) << toString(kind);
        for (const PropertyInfo& property : properties) {
            const auto text = elementProperty(value, property.key);
            ASSERT_TRUE(text) << toString(kind) << "." << property.key;
            ElementValue copy = value;
            if (property.key == "id") continue;
            EXPECT_EQ(setElementProperty(copy, property.key, *text), "") << toString(kind) << "." << property.key;
            EXPECT_TRUE(copy == value) << toString(kind) << "." << property.key << " = '" << *text << "'";
        }
    }
}

TEST(ElementProperties, TextFormsOfCompoundValues) {
    ElementValue stair = defaultElement(ElementKind::Stair);
    setId(stair, "stair-1");
    ASSERT_EQ(setElementProperty(stair, "quads", "0,0,0, 2.5,0,1.6, 1.2; 2.5,0,1.6, 3.5,0,1.6, 1.2"), "");
    EXPECT_EQ(elementProperty(stair, "quads"), "0, 0, 0, 2.5, 0, 1.6, 1.2; 2.5, 0, 1.6, 3.5, 0, 1.6, 1.2");
    EXPECT_EQ(setElementProperty(stair, "quads", "1,2,3"),
              "quads: quad 1: expected 7 numbers separated by commas, got '1,2,3'");

    ElementValue ap = defaultElement(ElementKind::AccessPoint);
    setId(ap, "ap-1");
    EXPECT_EQ(elementProperty(ap, "position"), "");
    ASSERT_EQ(setElementProperty(ap, "position", "1, 2, 2.5"), "");
    EXPECT_EQ(elementProperty(ap, "position"), "1, 2, 2.5");
    ASSERT_EQ(setElementProperty(ap, "position", ""), "");
    EXPECT_FALSE(std::get<AccessPoint>(ap).position);

    EXPECT_EQ(setElementProperty(ap, "colour", "red"), "a access-point has no property 'colour'");
    EXPECT_EQ(setElementProperty(ap, "id", " "), "id: must not be empty");
}

TEST(ElementProperties, NumbersUseTheShortestExactForm) {
    EXPECT_EQ(formatNumber(0.1), "0.1");
    EXPECT_EQ(formatNumber(18.919999999999998), "18.919999999999998");
    EXPECT_EQ(formatNumber(3.0), "3");
    ElementValue wall = defaultElement(ElementKind::Wall);
    EXPECT_EQ(setElementProperty(wall, "thickness", "inf"), "thickness: 'inf' is not a finite number");
}

TEST(ElementProperties, FloorBackgroundFieldsNeedABackground) {
    FloorProperties floor;
    EXPECT_EQ(floorProperty(floor, "background.opacity"), "");
    EXPECT_EQ(setFloorProperty(floor, "background.opacity", "0.3"), "background.opacity: the floor has no background");
    floor.background = FloorBackground{};
    EXPECT_EQ(setFloorProperty(floor, "background.opacity", "1.5"), "background.opacity: must be between 0 and 1");
    ASSERT_EQ(setFloorProperty(floor, "background.opacity", "0.3"), "");
    EXPECT_DOUBLE_EQ(floor.background->opacity, 0.3);
}

}  // namespace
