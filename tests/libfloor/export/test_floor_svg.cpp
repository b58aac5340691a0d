// SPDX-License-Identifier: GPL-3.0-or-later
#include <libfloor/export/floor_svg.hpp>
#include <libfloor/geometry/building_geometry.hpp>

#include "export_test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <set>

namespace libfloor {
namespace {

using testing::planTestBuilding;
using testing::scratchDirectory;

std::size_t count(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size())) ++n;
    return n;
}

// Parses the file with Python's XML parser: the plan must be well-formed XML.
bool wellFormedXml(const std::string& svg, const std::string& name) {
    const auto path = scratchDirectory("xml-" + name) / (name + ".svg");
    std::ofstream(path, std::ios::binary) << svg;
    const std::string command = "/usr/bin/python3 -c 'import xml.dom.minidom,sys; xml.dom.minidom.parse(sys.argv[1])' \"" +
                                path.string() + "\"";
    return std::system(command.c_str()) == 0;
}

TEST(FloorSvg, DrawsRoomNamesEscaped) {
    const std::string svg = renderFloorSvg(planTestBuilding(), "ground");
    EXPECT_NE(svg.find(">Office 1</text>"), std::string::npos);
    EXPECT_NE(svg.find(">R&amp;D &lt;Lab&gt;</text>"), std::string::npos);
    EXPECT_NE(svg.find(">Café &quot;Zur Post&quot;</text>"), std::string::npos) << "UTF-8 stays";
    EXPECT_NE(svg.find("Plan &amp; Test"), std::string::npos);
    EXPECT_NE(svg.find("class=\"room not-walkable\" data-id=\"r-shop\""), std::string::npos);
}

TEST(FloorSvg, IsWellFormedXml) {
    if (!std::ifstream("/usr/bin/python3")) GTEST_SKIP() << "/usr/bin/python3 is needed to check the XML";
    const Building building = planTestBuilding();
    EXPECT_TRUE(wellFormedXml(renderFloorSvg(building, "ground"), "ground"));
    EXPECT_TRUE(wellFormedXml(renderFloorSvg(building, "first"), "first"));
}

TEST(FloorSvg, OneArcPerSwingLeaf) {
    const std::string svg = renderFloorSvg(planTestBuilding(), "ground");
    // Two swing doors with one leaf each, one double swing door with two.
    EXPECT_EQ(count(svg, "class=\"door-arc\""), 4u);
    EXPECT_EQ(count(svg, "class=\"door-revolving\""), 1u);
    for (const char* id : {"d-main", "d-terrace", "d-office", "d-lab", "d-double", "d-gap"})
        EXPECT_NE(svg.find("data-id=\"" + std::string(id) + "\""), std::string::npos) << id;
    EXPECT_NE(svg.find("class=\"door sliding\""), std::string::npos);
    EXPECT_NE(svg.find("class=\"door opening\""), std::string::npos);
    EXPECT_EQ(count(svg, "class=\"window\""), 2u);
}

TEST(FloorSvg, ArcRunsFromClosedToOpenLeafWithQuarterRadius) {
    const std::string svg = renderFloorSvg(planTestBuilding(), "ground", {.pixelsPerMetre = 10.0});
    // Every arc's radius is the leaf width in pixels: 0.9 m doors and the 0.8 m double leaves.
    const std::regex arc("class=\"door-arc\" d=\"M[-0-9.]+ [-0-9.]+ A([0-9.]+) ([0-9.]+) 0 0 [01] ");
    std::multiset<std::string> radii;
    for (auto it = std::sregex_iterator(svg.begin(), svg.end(), arc); it != std::sregex_iterator(); ++it)
        radii.insert((*it)[1]);
    EXPECT_EQ(radii, (std::multiset<std::string>{"8", "8", "9", "9"}));
}

TEST(FloorSvg, HasScaleBarNorthArrowAndLegend) {
    const std::string svg = renderFloorSvg(planTestBuilding(), "ground");
    // The floor's content is 26 m wide: a fifth is 5.2 m, so the bar is 5 m.
    EXPECT_NE(svg.find("class=\"scale-bar\" data-metres=\"5\""), std::string::npos);
    EXPECT_NE(svg.find(">5 m</text>"), std::string::npos);
    EXPECT_NE(svg.find("class=\"north-arrow\" data-angle=\"90\""), std::string::npos);
    for (const char* entry : {">concrete</text>", ">brick</text>", ">glass</text>", ">drywall</text>", ">wood</text>",
                              ">metal</text>", ">outdoor</text>", ">not walkable</text>", ">stair</text>",
                              ">escalator</text>", ">ramp</text>", ">elevator</text>", ">access point</text>",
                              ">beacon</text>", ">point of interest</text>"})
        EXPECT_NE(svg.find(entry), std::string::npos) << entry;
}

TEST(FloorSvg, DrawsEveryElementKind) {
    const std::string svg = renderFloorSvg(planTestBuilding(), "ground");
    for (const char* id : {"hall", "terrace", "shaft", "w-south", "w-east", "w-north", "w-west", "w-office",
                           "stair-1", "esc-1", "ramp-1", "lift-1", "poi-info", "ap-1", "beacon-1"})
        EXPECT_NE(svg.find("data-id=\"" + std::string(id) + "\""), std::string::npos) << id;
    EXPECT_NE(svg.find("data-material=\"glass\""), std::string::npos);
    EXPECT_NE(svg.find(">Information</text>"), std::string::npos);
    EXPECT_NE(svg.find(">AP Hall</text>"), std::string::npos);
    EXPECT_NE(svg.find("fill-rule=\"evenodd\""), std::string::npos);
    // The shaft lies inside the hall: a hole of the hall's path, drawn as a dashed outline only.
    EXPECT_NE(svg.find("class=\"floor-remove\" data-id=\"shaft\" d=\"M"), std::string::npos);
    EXPECT_EQ(count(svg, "class=\"floor-indoor\""), 1u);
    EXPECT_EQ(count(svg, "class=\"floor-outdoor\""), 1u);
}

TEST(FloorSvg, StairsAndElevatorsAppearOnEveryFloorTheyServe) {
    const std::string svg = renderFloorSvg(planTestBuilding(), "first");
    EXPECT_NE(svg.find("data-id=\"stair-1\""), std::string::npos);
    EXPECT_NE(svg.find("data-id=\"lift-1\""), std::string::npos);
    EXPECT_EQ(svg.find("data-id=\"poi-info\""), std::string::npos) << "points of interest are per floor";
    EXPECT_EQ(svg.find("data-id=\"ap-1\""), std::string::npos);
}

TEST(FloorSvg, SameBuildingGivesSameBytes) {
    const Building building = planTestBuilding();
    EXPECT_EQ(renderFloorSvg(building, "ground"), renderFloorSvg(building, "ground"));
    EXPECT_EQ(renderFloorSvg(building, "ground"), renderFloorSvg(Building(building), "ground"));
}

// Walls joined beforehand (a build's BuildingGeometry, the editor's joined walls) draw the same
// bytes and report the same diagnostics as walls joined by renderFloorSvg itself.
TEST(FloorSvg, WallsJoinedBeforehandDrawTheSameBytes) {
    Building building = planTestBuilding();
    Wall dot = building.floors[0].walls.front();
    dot.id = "dot";
    dot.end = dot.start;
    building.floors[0].walls.push_back(dot);
    const BuildingGeometry geometry = computeBuildingGeometry(building);
    for (std::size_t f = 0; f < building.floors.size(); ++f) {
        const std::string& id = building.floors[f].id;
        std::vector<Diagnostic> own, given;
        const std::string joinedHere = renderFloorSvg(building, id, {}, &own);
        EXPECT_EQ(renderFloorSvg(building, id, geometry.floors[f], {}, &given), joinedHere) << id;
        EXPECT_EQ(given, own) << id;
        EXPECT_EQ(renderFloorSvg(building, id, computeWallFootprints(building.floors[f])), joinedHere) << id;
    }
    std::vector<Diagnostic> ground;
    renderFloorSvg(building, "ground", {}, &ground);
    EXPECT_TRUE(std::any_of(ground.begin(), ground.end(), [](const Diagnostic& d) {
        return d.code == "wall-zero-length" && d.elementId == "dot" && d.pointer.starts_with("/floors/0");
    }));
    std::vector<Diagnostic> unknown;
    EXPECT_EQ(renderFloorSvg(building, "roof", geometry.floors[0], {}, &unknown), "");
    ASSERT_EQ(unknown.size(), 1u);
    EXPECT_EQ(unknown[0].code, "unknown-floor");
}

TEST(FloorSvg, UnknownFloorIsAnErrorNamingIt) {
    std::vector<Diagnostic> diagnostics;
    EXPECT_EQ(renderFloorSvg(planTestBuilding(), "roof", {}, &diagnostics), "");
    ASSERT_EQ(diagnostics.size(), 1u);
    EXPECT_EQ(diagnostics[0].severity, Severity::Error);
    EXPECT_EQ(diagnostics[0].code, "unknown-floor");
    EXPECT_EQ(diagnostics[0].elementId, "roof");
}

TEST(FloorSvg, NonFiniteElementsAreSkippedWithAWarning) {
    Building building = planTestBuilding();
    building.floors[0].rooms[1].points[2].x = std::nan("");
    building.floors[0].walls[4].end.y = INFINITY;
    std::vector<Diagnostic> diagnostics;
    const std::string svg = renderFloorSvg(building, "ground", {}, &diagnostics);
    EXPECT_EQ(svg.find("data-id=\"r-lab\""), std::string::npos);
    EXPECT_NE(svg.find("data-id=\"r-office\""), std::string::npos);
    bool roomWarned = false;
    bool wallWarned = false;
    for (const Diagnostic& d : diagnostics) {
        roomWarned |= d.elementId == "r-lab" && d.pointer == "/floors/0/rooms/1" && d.severity == Severity::Warning;
        wallWarned |= d.elementId == "w-office" && d.pointer == "/floors/0/walls/4";
    }
    EXPECT_TRUE(roomWarned);
    EXPECT_TRUE(wallWarned);
    EXPECT_FALSE(std::regex_search(svg, std::regex("[^a-z]-?(nan|inf)[^a-z]"))) << "no non-finite numbers";
}

TEST(FloorSvg, EmptyFloorStillGivesAPlan) {
    Building building;
    building.id = "empty";
    building.floors.push_back(Floor{});
    building.floors[0].id = "f";
    const std::string svg = renderFloorSvg(building, "f");
    EXPECT_NE(svg.find("class=\"scale-bar\""), std::string::npos);
    EXPECT_NE(svg.find("</svg>"), std::string::npos);
}

}  // namespace
}  // namespace libfloor
