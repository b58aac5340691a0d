// SPDX-License-Identifier: GPL-3.0-or-later
// Exports of the sample buildings and of a generated building: glTF checked with the Khronos
// validator (tests/tools/validate-gltf.js, installed by the gltf_validator fixture), OBJ counts,
// and the SVG plan of every floor (well-formed, with the room names).
#include <libfloor/export/floor_svg.hpp>
#include <libfloor/export/mesh_export.hpp>
#include <libfloor/generate/building_generator.hpp>
#include <libfloor/geometry/building_mesh.hpp>
#include <libfloor/io/atomic_file.hpp>
#include <libfloor/io/floorplan_json.hpp>

#include "export_test_support.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <sys/wait.h>

namespace libfloor {
namespace {

using testing::readBytes;
using testing::scratchDirectory;

struct ValidatorRun {
    int exitCode = -1;
    std::string output;
};

std::string quoted(const std::string& text) {
    std::string out = "'";
    for (const char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

ValidatorRun runValidator(const std::string& file) {
    ValidatorRun run;
    const std::string command = quoted(FLOOR_NODE_EXECUTABLE) + " " + quoted(FLOOR_GLTF_VALIDATOR) + " " + quoted(file) + " 2>&1";
    FILE* pipe = ::popen(command.c_str(), "r");
    if (!pipe) return run;
    std::array<char, 4096> buffer{};
    while (const std::size_t got = std::fread(buffer.data(), 1, buffer.size(), pipe)) run.output.append(buffer.data(), got);
    const int status = ::pclose(pipe);
    run.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return run;
}

void expectValidGltf(const std::string& file) {
    ASSERT_STRNE(FLOOR_NODE_EXECUTABLE, "")
        << "Node.js was not found when the build was configured: the glTF validator needs it "
           "(install nodejs and npm, then re-run cmake)";
    const ValidatorRun run = runValidator(file);
    EXPECT_EQ(run.exitCode, 0) << run.output;
    EXPECT_NE(run.output.find("numErrors=0 "), std::string::npos) << run.output;
    std::cout << run.output;
}

std::size_t countLines(const std::string& text, const std::string& prefix) {
    std::istringstream in(text);
    std::size_t n = 0;
    for (std::string line; std::getline(in, line);) n += line.rfind(prefix, 0) == 0;
    return n;
}

std::size_t nonDegenerateTriangles(const BuildingMesh& mesh) {
    std::size_t n = 0;
    for (const MeshPart& part : mesh.parts) {
        for (const auto& t : part.triangles) {
            const Vec3 a = part.vertices[t[0]], b = part.vertices[t[1]], c = part.vertices[t[2]];
            n += length(cross(b - a, c - a)) > 1e-12;
        }
    }
    return n;
}

void exportAndValidate(const Building& building, const std::string& name) {
    const BuildingMesh mesh = buildBuildingMesh(building);
    ASSERT_FALSE(mesh.parts.empty());
    const auto directory = scratchDirectory("samples-" + name);
    std::string error;
    for (const MeshFormat format : {MeshFormat::Glb, MeshFormat::Gltf}) {
        const std::string path = (directory / (name + "." + std::string(toString(format)))).string();
        ASSERT_TRUE(exportMesh(mesh, building, format, path, {}, &error)) << error;
        std::cout << path << ": " << readBytes(path).size() << " bytes\n";
        expectValidGltf(path);
    }
    // Same input, same bytes, also for a real building.
    const std::string again = (directory / (name + "-again.glb")).string();
    ASSERT_TRUE(exportMesh(mesh, building, MeshFormat::Glb, again, {}, &error)) << error;
    EXPECT_EQ(readBytes(again), readBytes(directory / (name + ".glb")));

    const std::string obj = (directory / (name + ".obj")).string();
    ASSERT_TRUE(exportMesh(mesh, building, MeshFormat::Obj, obj, {}, &error)) << error;
    const std::string objText = readBytes(obj);
    EXPECT_EQ(countLines(objText, "f "), nonDegenerateTriangles(mesh));
    EXPECT_GT(countLines(objText, "v "), 0u);
    // The OBJ names its material library, and that library defines every material the faces use.
    EXPECT_EQ(countLines(objText, "mtllib " + name + ".mtl"), 1u);
    const std::string mtl = readBytes(directory / (name + ".mtl"));
    std::istringstream objLines(objText);
    std::size_t used = 0;
    for (std::string line; std::getline(objLines, line);) {
        if (line.rfind("usemtl ", 0) != 0) continue;
        ++used;
        EXPECT_EQ(countLines(mtl, "newmtl " + line.substr(7)), 1u) << line;
    }
    EXPECT_GT(used, 0u);

    // One floor only: still valid.
    const std::string single = (directory / (name + "-" + building.floors.front().id + ".glb")).string();
    ASSERT_TRUE(exportMesh(mesh, building, MeshFormat::Glb, single, {.floors = {building.floors.front().id}}, &error))
        << error;
    expectValidGltf(single);
}

// Loads a sample; fails (the samples are part of the repository) when it cannot be read.
std::optional<Building> loadSample(const std::string& name) {
    const std::string path = std::string(FLOOR_SOURCE_DIR) + "/samples/" + name + "/" + name + ".floorplan.json";
    LoadResult loaded = loadFloorplan(path);
    for (const Diagnostic& d : loaded.diagnostics)
        if (d.severity == Severity::Error) ADD_FAILURE() << formatDiagnostic(d, path);
    if (!loaded.building) ADD_FAILURE() << "cannot load " << path;
    return std::move(loaded.building);
}

bool wellFormedXml(const std::string& path) {
    const std::string command =
        "/usr/bin/python3 -c 'import xml.dom.minidom,sys; xml.dom.minidom.parse(sys.argv[1])' " + quoted(path);
    return std::system(command.c_str()) == 0;
}

void renderEveryFloor(const Building& building, const std::string& name) {
    const auto directory = scratchDirectory("plans-" + name);
    for (const Floor& floor : building.floors) {
        std::vector<Diagnostic> diagnostics;
        const std::string svg = renderFloorSvg(building, floor.id, {}, &diagnostics);
        ASSERT_FALSE(svg.empty()) << floor.id;
        for (const Diagnostic& d : diagnostics) EXPECT_NE(d.severity, Severity::Error) << d.message;
        const std::string path = (directory / (name + "-" + floor.id + ".svg")).string();
        std::string error;
        ASSERT_TRUE(writeFileAtomically(path, svg, &error)) << error;
        if (std::ifstream("/usr/bin/python3")) EXPECT_TRUE(wellFormedXml(path)) << path;
        for (const Room& room : floor.rooms) {
            if (room.points.size() < 3) continue;
            std::string escaped;
            for (const char c : room.name.empty() ? room.id : room.name) {
                if (c == '&') escaped += "&amp;";
                else if (c == '<') escaped += "&lt;";
                else if (c == '>') escaped += "&gt;";
                else if (c == '"') escaped += "&quot;";
                else escaped += c;
            }
            EXPECT_NE(svg.find(">" + escaped + "</text>"), std::string::npos) << floor.id << ": " << room.id;
        }
        EXPECT_NE(svg.find("class=\"scale-bar\""), std::string::npos);
        EXPECT_EQ(svg, renderFloorSvg(building, floor.id)) << "deterministic";
    }
}

TEST(ExportSamples, OfficeGltfIsValid) {
    const auto building = loadSample("office");
    ASSERT_TRUE(building);
    exportAndValidate(*building, "office");
}

TEST(ExportSamples, MuseumGltfIsValid) {
    const auto building = loadSample("museum");
    ASSERT_TRUE(building);
    exportAndValidate(*building, "museum");
}

TEST(ExportSamples, GeneratedBuildingGltfIsValid) {
    GeneratorOptions options;
    options.floors = 3;
    options.width = 60.0;
    options.depth = 40.0;
    options.accessPoints = 10;
    options.seed = 7;
    exportAndValidate(generateBuilding(options), "generated");
}

TEST(ExportSamples, OfficePlansHaveEveryRoomName) {
    const auto building = loadSample("office");
    ASSERT_TRUE(building);
    renderEveryFloor(*building, "office");
}

TEST(ExportSamples, MuseumPlansHaveEveryRoomName) {
    const auto building = loadSample("museum");
    ASSERT_TRUE(building);
    renderEveryFloor(*building, "museum");
}

TEST(ExportSamples, GeneratedPlansHaveEveryRoomName) {
    GeneratorOptions options;
    options.floors = 2;
    options.width = 60.0;
    options.depth = 40.0;
    options.accessPoints = 10;
    renderEveryFloor(generateBuilding(options), "generated");
}

}  // namespace
}  // namespace libfloor
