// SPDX-License-Identifier: GPL-3.0-or-later
// An importer's notes with their elements (importIssues): which element a note links to and
// what its source says.

#include "core/import_issues.hpp"

#include <gtest/gtest.h>

using namespace libfloor;
using namespace libfloor::editor;

namespace {

Building twoFloors() {
    Building building;
    Floor f0;
    f0.id = "F0";
    Room room;
    room.id = "F0-room-1";
    f0.rooms.push_back(room);
    Wall wall;
    wall.id = "F0-wall-2";
    Door door;
    door.id = "F0-door-1";
    wall.doors.push_back(door);
    f0.walls.push_back(wall);
    Floor f1;
    f1.id = "F1";
    building.floors = {f0, f1};
    return building;
}

Diagnostic note(std::string elementId, std::string message) {
    Diagnostic d = makeDiagnostic(Severity::Warning, "some-code", std::move(elementId), "/features/4", std::move(message));
    d.line = 12;
    return d;
}

std::string linkOf(const Diagnostic& d) { return importIssues({d}, twoFloors(), QStringLiteral("/data/plan.geojson")).front().elementId; }

}  // namespace

TEST(ImportIssues, TheSourceIdWhenItIsAnElement) {
    EXPECT_EQ(linkOf(note("F0-room-1", "room 'F0-door-1' is odd")), "F0-room-1");
}

TEST(ImportIssues, ElseTheFirstQuotedElementOfTheMessage) {
    EXPECT_EQ(linkOf(note("way/7", "feature 4 (id 'way/7'): door 'F0-door-1' cuts wall 'F0-wall-2'")), "F0-door-1");
    // An apostrophe before the quotes shifts the pairs; the id is still found.
    EXPECT_EQ(linkOf(note("", "the building's door 'F0-door-1' is narrowed")), "F0-door-1");
}

TEST(ImportIssues, ElseAFloor) {
    EXPECT_EQ(linkOf(note("F1", "floor image is missing")), "F1");
    EXPECT_EQ(linkOf(note("", "floor 'F1' has no outline; polygon 'F1-bounds' is its box")), "F1");
    // An element quoted in the message wins over the floor named as the source.
    EXPECT_EQ(linkOf(note("F0", "ring of unit 'F0-room-1' dropped")), "F0-room-1");
}

TEST(ImportIssues, NoneForAFeatureLeftOut) {
    EXPECT_EQ(linkOf(note("feature-9", "door is not imported as 'F0-door-9': no wall lies within 0.3 m")), "");
    EXPECT_EQ(linkOf(note("", "has no geometry; it is left out")), "");
}

TEST(ImportIssues, TheSourceNamesTheFileTheFeatureAndWhereItIs) {
    const std::vector<ImportIssue> issues =
        importIssues({note("way/7", "x"), makeDiagnostic(Severity::Info, "c", "", "", "y")}, twoFloors(), QStringLiteral("/data/imdf/"));
    ASSERT_EQ(issues.size(), 2u);
    EXPECT_EQ(issues[0].source, QStringLiteral("imdf · way/7 · /features/4 · line 12"));
    EXPECT_EQ(issues[1].source, QStringLiteral("imdf"));
    EXPECT_EQ(issues[0].diagnostic, note("way/7", "x"));
}
