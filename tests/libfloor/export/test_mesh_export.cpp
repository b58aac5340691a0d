// SPDX-License-Identifier: GPL-3.0-or-later
#include <libfloor/export/mesh_export.hpp>

#include <libfloor/export/display_palette.hpp>

#include "export_test_support.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>

namespace libfloor {
namespace {

using testing::boxPart;
using testing::handBuiltMesh;
using testing::readBytes;
using testing::scratchDirectory;
using testing::twoFloorBuilding;

nlohmann::json glbJson(const std::string& bytes) {
    if (bytes.size() < 20 || bytes.compare(0, 4, "glTF") != 0) return {};
    std::uint32_t chunkLength = 0;
    std::memcpy(&chunkLength, bytes.data() + 12, 4);
    if (bytes.compare(16, 4, "JSON") != 0 || 20 + chunkLength > bytes.size()) return {};
    return nlohmann::json::parse(bytes.substr(20, chunkLength));
}

std::set<std::string> nodeNames(const nlohmann::json& gltf) {
    std::set<std::string> names;
    for (const auto& node : gltf.at("nodes")) names.insert(node.value("name", ""));
    return names;
}

const nlohmann::json* nodeNamed(const nlohmann::json& gltf, const std::string& name) {
    for (const auto& node : gltf.at("nodes"))
        if (node.value("name", "") == name) return &node;
    return nullptr;
}

std::vector<std::string> childNames(const nlohmann::json& gltf, const nlohmann::json& node) {
    std::vector<std::string> names;
    for (const auto& child : node.value("children", nlohmann::json::array()))
        names.push_back(gltf.at("nodes").at(child.get<std::size_t>()).value("name", ""));
    return names;
}

TEST(MeshExport, FormatFromPathAndSideFiles) {
    EXPECT_EQ(meshFormatFromPath("a/b.glb"), MeshFormat::Glb);
    EXPECT_EQ(meshFormatFromPath("b.GLTF"), MeshFormat::Gltf);
    EXPECT_EQ(meshFormatFromPath("b.obj"), MeshFormat::Obj);
    EXPECT_EQ(meshFormatFromPath("b.stl"), std::nullopt);
    EXPECT_EQ(meshFormatFromPath("glb"), std::nullopt);
    EXPECT_EQ(meshExportFiles(MeshFormat::Gltf, "out/m.gltf"),
              (std::vector<std::string>{"out/m.gltf", "out/m.bin"}));
    EXPECT_EQ(meshExportFiles(MeshFormat::Obj, "m.obj"), (std::vector<std::string>{"m.obj", "m.mtl"}));
    EXPECT_EQ(toString(MeshFormat::Glb), "glb");
}

TEST(MeshExport, GlbHasFloorClassAndMaterialNodes) {
    const auto directory = scratchDirectory("glb-nodes");
    const std::string path = (directory / "model.glb").string();
    std::string error;
    ASSERT_TRUE(exportMesh(handBuiltMesh(), twoFloorBuilding(), MeshFormat::Glb, path, {}, &error)) << error;
    const nlohmann::json gltf = glbJson(readBytes(path));
    ASSERT_TRUE(gltf.is_object());

    const auto names = nodeNames(gltf);
    for (const char* expected : {"Test Building", "floor:ground", "floor:first", "ground:walls",
                                 "ground:glass", "ground:doors", "ground:slabs", "ground:stairs",
                                 "first:walls", "ground:walls:concrete", "ground:glass:glass", "ground:doors:door",
                                 "ground:slabs:slab", "ground:stairs:stair", "first:walls:brick"}) {
        EXPECT_TRUE(names.count(expected)) << "missing node " << expected;
    }
    EXPECT_FALSE(names.count("ground:escalators")) << "classes without parts get no node";

    // The hierarchy: root -> floors (model order) -> classes -> materials.
    const auto& scene = gltf.at("scenes").at(gltf.value("scene", 0));
    ASSERT_EQ(scene.at("nodes").size(), 1u);
    const auto& root = gltf.at("nodes").at(scene.at("nodes").at(0).get<std::size_t>());
    EXPECT_EQ(root.value("name", ""), "Test Building");
    EXPECT_EQ(childNames(gltf, root), (std::vector<std::string>{"floor:ground", "floor:first"}));
    EXPECT_EQ(childNames(gltf, *nodeNamed(gltf, "floor:ground")),
              (std::vector<std::string>{"ground:walls", "ground:glass", "ground:doors", "ground:slabs",
                                        "ground:stairs"}));
    EXPECT_EQ(childNames(gltf, *nodeNamed(gltf, "ground:walls")), (std::vector<std::string>{"ground:walls:concrete"}));
    const auto* wall = nodeNamed(gltf, "ground:walls:concrete");
    ASSERT_TRUE(wall && wall->contains("mesh"));
    EXPECT_EQ(gltf.at("meshes").at(wall->at("mesh").get<std::size_t>()).value("name", ""), "ground:walls:concrete");

    // Materials: one per wall material and per class, glass blended.
    std::set<std::string> materials;
    for (const auto& material : gltf.at("materials")) {
        materials.insert(material.value("name", ""));
        if (material.value("name", "") == "glass") {
            EXPECT_EQ(material.value("alphaMode", ""), "BLEND");
            EXPECT_NEAR(material.at("pbrMetallicRoughness").at("baseColorFactor").at(3).get<double>(),
                        displayMaterial(WallMaterial::Glass).opacity, 1e-6);
        }
    }
    EXPECT_EQ(materials, (std::set<std::string>{"brick", "concrete", "door", "glass", "slab", "stair"}));
}

TEST(MeshExport, PositionsAreYUpMetres) {
    const auto directory = scratchDirectory("glb-frame");
    const std::string path = (directory / "model.glb").string();
    ASSERT_TRUE(exportMesh(handBuiltMesh(), twoFloorBuilding(), MeshFormat::Glb, path));
    const nlohmann::json gltf = glbJson(readBytes(path));
    std::array<double, 3> low{1e9, 1e9, 1e9};
    std::array<double, 3> high{-1e9, -1e9, -1e9};
    for (const auto& mesh : gltf.at("meshes")) {
        for (const auto& primitive : mesh.at("primitives")) {
            const auto& accessor = gltf.at("accessors").at(primitive.at("attributes").at("POSITION").get<std::size_t>());
            for (std::size_t k = 0; k < 3; ++k) {
                low[k] = std::min(low[k], accessor.at("min").at(k).get<double>());
                high[k] = std::max(high[k], accessor.at("max").at(k).get<double>());
            }
        }
    }
    // Building x in [0, 10], y in [-0.05, 10.1], z in [-0.2, 6]  ->  (x, z, -y).
    EXPECT_NEAR(low[0], 0.0, 1e-5);
    EXPECT_NEAR(high[0], 10.0, 1e-5);
    EXPECT_NEAR(low[1], -0.2, 1e-5);
    EXPECT_NEAR(high[1], 6.0, 1e-5);
    EXPECT_NEAR(low[2], -10.1, 1e-5);
    EXPECT_NEAR(high[2], 0.05, 1e-5);
}

TEST(MeshExport, SameMeshGivesSameBytes) {
    const auto directory = scratchDirectory("deterministic");
    for (const MeshFormat format : {MeshFormat::Glb, MeshFormat::Gltf, MeshFormat::Obj}) {
        const std::string path = (directory / ("model." + std::string(toString(format)))).string();
        ASSERT_TRUE(exportMesh(handBuiltMesh(), twoFloorBuilding(), format, path));
        std::vector<std::string> first;
        for (const auto& file : meshExportFiles(format, path)) first.push_back(readBytes(file));
        ASSERT_TRUE(exportMesh(handBuiltMesh(), twoFloorBuilding(), format, path));
        std::vector<std::string> second;
        for (const auto& file : meshExportFiles(format, path)) second.push_back(readBytes(file));
        EXPECT_EQ(first, second) << toString(format);
        for (const auto& bytes : first) EXPECT_FALSE(bytes.empty()) << toString(format);
    }
    // The glb refers to nothing outside itself: another name gives the same bytes too.
    const std::string other = (directory / "other.glb").string();
    ASSERT_TRUE(exportMesh(handBuiltMesh(), twoFloorBuilding(), MeshFormat::Glb, other));
    EXPECT_EQ(readBytes(other), readBytes(directory / "model.glb"));
    // Atomic writing leaves no temporary files behind.
    for (const auto& entry : std::filesystem::directory_iterator(directory))
        EXPECT_EQ(entry.path().string().find(".tmp"), std::string::npos) << entry.path();
}

TEST(MeshExport, GltfRefersToItsBinByFinalName) {
    const auto directory = scratchDirectory("gltf-bin");
    const std::string path = (directory / "office model.gltf").string();
    ASSERT_TRUE(exportMesh(handBuiltMesh(), twoFloorBuilding(), MeshFormat::Gltf, path));
    const nlohmann::json gltf = nlohmann::json::parse(readBytes(path));
    ASSERT_EQ(gltf.at("buffers").size(), 1u);
    const std::string uri = gltf.at("buffers").at(0).at("uri").get<std::string>();
    EXPECT_TRUE(uri == "office model.bin" || uri == "office%20model.bin") << uri;
    const std::string bin = readBytes(directory / "office model.bin");
    EXPECT_EQ(bin.size(), gltf.at("buffers").at(0).at("byteLength").get<std::size_t>());
}

TEST(MeshExport, ObjHasExpectedVertexAndFaceCounts) {
    const auto directory = scratchDirectory("obj");
    const std::string path = (directory / "model.obj").string();
    const BuildingMesh mesh = handBuiltMesh();
    ASSERT_TRUE(exportMesh(mesh, twoFloorBuilding(), MeshFormat::Obj, path));

    // OBJ lists every distinct position and normal once; faces are the triangles.
    std::set<std::array<float, 3>> positions;
    std::size_t triangles = 0;
    for (const MeshPart& part : mesh.parts) {
        for (const Vec3& v : part.vertices)
            positions.insert({static_cast<float>(v.x), static_cast<float>(v.z), static_cast<float>(-v.y)});
        triangles += part.triangles.size();
    }
    std::istringstream obj(readBytes(path));
    std::size_t v = 0, vn = 0, f = 0, groups = 0;
    std::string line, mtllib;
    std::set<std::string> usedMaterials;
    while (std::getline(obj, line)) {
        if (line.rfind("v ", 0) == 0) ++v;
        if (line.rfind("vn ", 0) == 0) ++vn;
        if (line.rfind("f ", 0) == 0) ++f;
        if (line.rfind("g ", 0) == 0 || line.rfind("o ", 0) == 0) ++groups;
        if (line.rfind("mtllib ", 0) == 0) mtllib = line.substr(7);
        if (line.rfind("usemtl ", 0) == 0) usedMaterials.insert(line.substr(7));
    }
    EXPECT_EQ(v, positions.size());
    EXPECT_EQ(vn, 6u) << "axis-aligned boxes have six distinct face normals";
    EXPECT_EQ(f, triangles);
    EXPECT_GE(groups, mesh.parts.size());
    EXPECT_EQ(mtllib, "model.mtl");
    EXPECT_EQ(usedMaterials, (std::set<std::string>{"brick", "concrete", "door", "glass", "slab", "stair"}));
    const std::string mtl = readBytes(directory / "model.mtl");
    EXPECT_NE(mtl.find("newmtl glass"), std::string::npos);
    EXPECT_NE(readBytes(path).find("wall-north"), std::string::npos) << "element ids name the groups";
}

TEST(MeshExport, FloorFilterKeepsOnlyTheSelectedFloors) {
    const auto directory = scratchDirectory("filter");
    const std::string path = (directory / "first.glb").string();
    ASSERT_TRUE(exportMesh(handBuiltMesh(), twoFloorBuilding(), MeshFormat::Glb, path, {.floors = {"first"}}));
    const auto names = nodeNames(glbJson(readBytes(path)));
    EXPECT_TRUE(names.count("floor:first"));
    EXPECT_TRUE(names.count("first:walls:brick"));
    EXPECT_FALSE(names.count("floor:ground"));
    EXPECT_FALSE(names.count("ground:walls:concrete"));
}

TEST(MeshExport, GltfMergesTheElementsOfOneClassAndMaterialIntoOneMesh) {
    // Three concrete walls and one brick wall on one floor: two wall meshes, all triangles kept.
    BuildingMesh mesh;
    for (int i = 0; i < 3; ++i)
        mesh.parts.push_back(boxPart("ground", MeshClass::Wall, "concrete-" + std::to_string(i), WallMaterial::Concrete,
                                     {2.0 * i, 0, 0}, {2.0 * i + 1, 0.2, 3}));
    mesh.parts.push_back(boxPart("ground", MeshClass::Wall, "brick-0", WallMaterial::Brick, {0, 5, 0}, {1, 5.2, 3}));
    const auto directory = scratchDirectory("merge");
    const std::string path = (directory / "m.glb").string();
    std::string error;
    ASSERT_TRUE(exportMesh(mesh, twoFloorBuilding(), MeshFormat::Glb, path, {}, &error)) << error;
    const nlohmann::json gltf = glbJson(readBytes(path));
    ASSERT_TRUE(gltf.is_object());
    EXPECT_EQ(childNames(gltf, *nodeNamed(gltf, "ground:walls")),
              (std::vector<std::string>{"ground:walls:brick", "ground:walls:concrete"}));
    ASSERT_EQ(gltf.at("meshes").size(), 2u);
    auto trianglesOf = [&](const std::string& node) {
        const auto& m = gltf.at("meshes").at(nodeNamed(gltf, node)->at("mesh").get<std::size_t>());
        return gltf.at("accessors").at(m.at("primitives").at(0).at("indices").get<std::size_t>()).at("count").get<std::size_t>() / 3;
    };
    EXPECT_EQ(trianglesOf("ground:walls:concrete"), 3 * mesh.parts[0].triangles.size());
    EXPECT_EQ(trianglesOf("ground:walls:brick"), mesh.parts[3].triangles.size());
    // OBJ keeps a group per element.
    const std::string obj = (directory / "m.obj").string();
    ASSERT_TRUE(exportMesh(mesh, twoFloorBuilding(), MeshFormat::Obj, obj, {}, &error)) << error;
    for (const char* id : {"concrete-0", "concrete-1", "concrete-2", "brick-0"})
        EXPECT_NE(readBytes(obj).find(id), std::string::npos) << id;
}

TEST(MeshExport, DegenerateTrianglesAreLeftOut) {
    BuildingMesh mesh;
    MeshPart part = boxPart("ground", MeshClass::Wall, "w", WallMaterial::Concrete, {0, 0, 0}, {1, 1, 1});
    part.triangles.push_back({0, 0, 1});  // no area
    mesh.parts.push_back(part);
    const auto directory = scratchDirectory("degenerate");
    const std::string path = (directory / "m.obj").string();
    ASSERT_TRUE(exportMesh(mesh, twoFloorBuilding(), MeshFormat::Obj, path));
    std::istringstream obj(readBytes(path));
    std::size_t faces = 0;
    for (std::string line; std::getline(obj, line);) faces += line.rfind("f ", 0) == 0;
    EXPECT_EQ(faces, 12u);
}

TEST(MeshExport, BadInputGivesErrorsNamingTheElement) {
    const auto directory = scratchDirectory("errors");
    const std::string path = (directory / "m.glb").string();
    const Building building = twoFloorBuilding();
    std::string error;

    EXPECT_FALSE(exportMesh(handBuiltMesh(), building, MeshFormat::Glb, path, {.floors = {"roof"}}, &error));
    EXPECT_NE(error.find("'roof'"), std::string::npos) << error;

    BuildingMesh badIndex;
    badIndex.parts.push_back(boxPart("ground", MeshClass::Wall, "w-bad", WallMaterial::Brick, {0, 0, 0}, {1, 1, 1}));
    badIndex.parts.back().triangles.push_back({0, 1, 99});
    EXPECT_FALSE(exportMesh(badIndex, building, MeshFormat::Glb, path, {}, &error));
    EXPECT_NE(error.find("'w-bad'"), std::string::npos) << error;
    EXPECT_NE(error.find("99"), std::string::npos) << error;

    BuildingMesh notFinite;
    notFinite.parts.push_back(boxPart("ground", MeshClass::Wall, "w-nan", WallMaterial::Brick, {0, 0, 0}, {1, 1, 1}));
    notFinite.parts.back().vertices[3].x = std::nan("");
    EXPECT_FALSE(exportMesh(notFinite, building, MeshFormat::Glb, path, {}, &error));
    EXPECT_NE(error.find("'w-nan'"), std::string::npos) << error;

    BuildingMesh unknownFloor;
    unknownFloor.parts.push_back(boxPart("cellar", MeshClass::Slab, "s-1", WallMaterial::Concrete, {0, 0, 0}, {1, 1, 1}));
    EXPECT_FALSE(exportMesh(unknownFloor, building, MeshFormat::Glb, path, {}, &error));
    EXPECT_NE(error.find("'s-1'"), std::string::npos) << error;
    EXPECT_NE(error.find("'cellar'"), std::string::npos) << error;

    EXPECT_FALSE(exportMesh(BuildingMesh{}, building, MeshFormat::Glb, path, {}, &error));
    EXPECT_NE(error.find("nothing to export"), std::string::npos) << error;

    const std::string unwritable = (directory / "no-such-dir" / "m.glb").string();
    EXPECT_FALSE(exportMesh(handBuiltMesh(), building, MeshFormat::Glb, unwritable, {}, &error));
    EXPECT_NE(error.find(unwritable), std::string::npos) << error;
    EXPECT_FALSE(std::filesystem::exists(path)) << "failed exports write nothing";
}

TEST(MeshExport, ReplacesAnExistingFile) {
    const auto directory = scratchDirectory("replace");
    const std::string path = (directory / "m.glb").string();
    { std::ofstream(path) << "old content"; }
    ASSERT_TRUE(exportMesh(handBuiltMesh(), twoFloorBuilding(), MeshFormat::Glb, path));
    EXPECT_EQ(readBytes(path).compare(0, 4, "glTF"), 0);
}

}  // namespace
}  // namespace libfloor
