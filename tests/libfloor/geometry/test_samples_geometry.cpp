// SPDX-License-Identifier: GPL-3.0-or-later
// The sample buildings: every part closed (up to the thesis's T-junctions in walls with openings)
// and footprints disjoint. Prints the triangle counts.
#include "geometry_checks.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>
#include <map>

#include <libfloor/io/floorplan_json.hpp>

using namespace libfloor;
using namespace libfloor::test;

namespace {

void checkSample(const std::string& relative) {
    const std::string path = std::string(FLOOR_SOURCE_DIR) + "/" + relative;
    const LoadResult loaded = loadFloorplan(path);
    ASSERT_TRUE(loaded.building.has_value()) << path;
    for (const Floor& floor : loaded.building->floors) {
        EXPECT_EQ(footprintProblem(computeWallFootprints(floor)), "") << floor.id;
    }
    const BuildingMesh mesh = buildBuildingMesh(*loaded.building);
    std::map<std::string, std::size_t> perClass;
    std::size_t total = 0;
    for (const MeshPart& part : mesh.parts) {
        EXPECT_FALSE(hasNaN(part)) << part.elementId;
        EXPECT_EQ(closednessProblemWithTJunctions(part), "") << part.elementId;
        EXPECT_GT(signedVolume(part), 0.0) << part.elementId;
        perClass[std::string(toString(part.meshClass))] += part.triangles.size();
        total += part.triangles.size();
    }
    std::cout << relative << ": " << mesh.parts.size() << " parts, " << total << " triangles (";
    for (const auto& [name, count] : perClass) std::cout << " " << name << "=" << count;
    std::cout << " ), " << mesh.diagnostics.size() << " diagnostics\n";
    for (const Diagnostic& d : mesh.diagnostics) std::cout << "  " << formatDiagnostic(d, relative) << "\n";
}

}  // namespace

TEST(SampleGeometry, Office) { checkSample("samples/office/office.floorplan.json"); }
TEST(SampleGeometry, Museum) { checkSample("samples/museum/museum.floorplan.json"); }
