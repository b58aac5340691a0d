// SPDX-License-Identifier: GPL-3.0-or-later
// The property tables: every property of every kind reads back what it shows.

#include "core/element_properties.hpp"
#include "core/element_store.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>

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

TEST(ElementProperties, WalkWaypointsReadAsTimedPointsInAscendingTime) {
    ElementValue walk = defaultElement(ElementKind::Walk);
    setId(walk, "walk-1");
    std::get<ReferenceWalk>(walk).scans = {{100, {{"0a:00:00:00:00:01", -60.0, 2412}}}, {900, {}}};
    ASSERT_EQ(setElementProperty(walk, "waypoints", "0: 1, 2;1500:3.5,2 ; 4000: 3.5, 6"), "");
    EXPECT_EQ(elementProperty(walk, "waypoints"), "0: 1, 2; 1500: 3.5, 2; 4000: 3.5, 6");
    EXPECT_EQ(std::get<ReferenceWalk>(walk).waypoints[1], (Waypoint{1500, {3.5, 2.0}}));

    const ElementValue before = walk;
    EXPECT_EQ(setElementProperty(walk, "waypoints", "0: 1, 2; 1500: 3, 2; 1500: 4, 2"),
              "waypoints: waypoint 3: time 1500 ms is not after the previous waypoint's 1500 ms; times must ascend");
    EXPECT_EQ(setElementProperty(walk, "waypoints", "0: 1, 2; 2.5: 3, 2"),
              "waypoints: waypoint 2: '2.5' is not a time in whole milliseconds");
    EXPECT_EQ(setElementProperty(walk, "waypoints", "0: 1, 2; 3, 2"),
              "waypoints: waypoint 2: expected 't_ms: x, y', got '3, 2'");
    EXPECT_EQ(setElementProperty(walk, "waypoints", "0: 1"),
              "waypoints: waypoint 1: expected 2 numbers separated by commas, got '1'");
    EXPECT_TRUE(walk == before) << "a refused text changes nothing";

    // The scans are shown as their count and never edited.
    EXPECT_EQ(elementProperty(walk, "scans"), "2");
    EXPECT_EQ(setElementProperty(walk, "scans", "0"),
              "scans: is read-only: the scans come from the survey and are kept as they are");
    ASSERT_EQ(setElementProperty(walk, "waypoints", ""), "");
    EXPECT_TRUE(std::get<ReferenceWalk>(walk).waypoints.empty());
    EXPECT_EQ(std::get<ReferenceWalk>(walk).scans, std::get<ReferenceWalk>(before).scans);
    const auto keys = elementProperties(ElementKind::Walk);
    const auto scans = std::find_if(keys.begin(), keys.end(), [](const PropertyInfo& p) { return p.key == "scans"; });
    ASSERT_NE(scans, keys.end());
    EXPECT_TRUE(scans->readOnly);
}

TEST(ElementProperties, AccessPointModelsAreOneEntryPerModelKind) {
    ElementValue value = defaultElement(ElementKind::AccessPoint);
    setId(value, "ap-1");
    AccessPoint& ap = std::get<AccessPoint>(value);
    WifiModelParams fitted;
    fitted.model = "ldcw";
    fitted.position = Vec3{1, 2, 2.5};
    fitted.floor = "F0";
    fitted.txPower = -41.25;
    fitted.wallAttenuation = {{"concrete", -6.5}, {"door", -2}};
    fitted.rmse = 2.75;
    fitted.observations = 180;
    WifiModelParams regional;
    regional.model = "ldc-per-floor";
    regional.floorAttenuation = -9;
    regional.perFloorOffset = {{"F1", -4.5}};
    regional.region = "F1";
    ap.models = {fitted, regional};
    EXPECT_EQ(elementProperty(value, "models"),
              "ldcw: p0=-41.25, gamma=2, wall.concrete=-6.5, wall.door=-2; "
              "ldc-per-floor: p0=-40, gamma=2, floor=-9, region=F1");

    // Same number of entries: entry i keeps the hidden fields of entry i.
    ASSERT_EQ(setElementProperty(value, "models", "ldcw: p0=-39, gamma=2.5, wall.glass=-1; ldc-per-floor: region=F1"), "");
    EXPECT_DOUBLE_EQ(ap.models[0].txPower, -39.0);
    EXPECT_EQ(ap.models[0].wallAttenuation, (std::map<std::string, double>{{"glass", -1.0}}));
    EXPECT_EQ(ap.models[0].position, fitted.position);
    EXPECT_EQ(ap.models[0].rmse, 2.75);
    EXPECT_EQ(ap.models[0].observations, 180);
    EXPECT_EQ(ap.models[1].floorAttenuation, 0.0) << "a key left out takes its default";
    EXPECT_EQ(ap.models[1].perFloorOffset, regional.perFloorOffset);

    // One entry removed: the remaining one is matched by kind and region, not by position.
    ASSERT_EQ(setElementProperty(value, "models", "ldc-per-floor: p0=-43, region=F1"), "");
    ASSERT_EQ(ap.models.size(), 1u);
    EXPECT_EQ(ap.models[0].perFloorOffset, regional.perFloorOffset);
    EXPECT_FALSE(ap.models[0].position);

    const ElementValue before = value;
    EXPECT_EQ(setElementProperty(value, "models", "ldd: p0=-40"),
              "models: entry 1: 'ldd' is not a model kind (eld-empiric, ld, ldc, ldcw, ldc-per-floor, ldc-per-floor-inside)");
    EXPECT_EQ(setElementProperty(value, "models", "ld: p0=-40; ldcw: wall.plaster=-3"),
              "models: entry 2: 'plaster' is not a wall material (concrete, brick, drywall, wood, glass, "
              "metallized-glass, metal, unknown, door)");
    EXPECT_EQ(setElementProperty(value, "models", "ld: p0=-40, p0=-41"), "models: entry 1: 'p0' is given twice");
    EXPECT_EQ(setElementProperty(value, "models", "ld: power=-40"),
              "models: entry 1: unknown key 'power' (p0, gamma, floor, wall.<material>, region)");
    EXPECT_EQ(setElementProperty(value, "models", "ld: gamma=steep"), "models: entry 1: gamma: 'steep' is not a finite number");
    EXPECT_EQ(setElementProperty(value, "models", ": p0=-40"),
              "models: entry 1: expected '<model kind>: p0=..., gamma=...', got ': p0=-40'");
    EXPECT_TRUE(value == before) << "a refused text changes nothing";

    // Names the access point already carries stay editable (validation reports them separately).
    ap.models[0].model = "custom";
    ap.models[0].wallAttenuation = {{"plaster", -3}};
    ASSERT_EQ(setElementProperty(value, "models", "custom: p0=-45, wall.plaster=-3.5"), "");
    EXPECT_EQ(ap.models[0].wallAttenuation, (std::map<std::string, double>{{"plaster", -3.5}}));

    ASSERT_EQ(setElementProperty(value, "models", ""), "");
    EXPECT_TRUE(ap.models.empty()) << "an empty text removes every entry";
}

}  // namespace
