// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The format-independent scene a mesh export writes: named nodes, flat-shaded triangle lists
// in the y-up export frame, and materials. Built from a BuildingMesh, then handed to a writer.

#include <libfloor/export/mesh_export.hpp>
#include <libfloor/geometry/building_mesh.hpp>
#include <libfloor/model/building.hpp>

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace libfloor {

struct ExportMaterial {
    std::string name;
    std::array<double, 3> srgb{};    // 0..1, for formats that store display colours (OBJ)
    std::array<double, 3> linear{};  // 0..1, for glTF base colours
    double opacity = 1.0;
    double metallic = 0.0;
    double roughness = 0.9;
};

// Three consecutive vertices per triangle, each with the triangle's normal.
struct ExportMesh {
    std::string name;
    std::size_t material = 0;  // index into ExportScene::materials
    std::vector<std::array<float, 3>> positions;
    std::vector<std::array<float, 3>> normals;
};

struct ExportNode {
    std::string name;
    std::vector<ExportMesh> meshes;
    std::vector<ExportNode> children;
};

struct ExportScene {
    ExportNode root;
    std::vector<ExportMaterial> materials;
};

// The building frame (z up) to the export frame (y up): (x, y, z) -> (x, z, -y).
std::array<double, 3> toYUp(Vec3 point);

// What the nodes under a class node stand for.
enum class ExportGrouping {
    PerElement,   // one node and mesh per element, named with its id (OBJ groups)
    PerMaterial,  // one node and mesh per material, "<floorId>:<class>:<material>" (glTF: assimp's
                  // glTF writer copies its whole buffer for every accessor it adds, so thousands
                  // of element meshes take minutes where a few dozen take a second)
};

// Groups the parts of the selected floors into floor, class and element (or material) nodes.
// nullopt and `error` set when a part names an unknown floor, has an index out of range or a
// non-finite vertex, when the filter names an unknown floor, or when nothing is left to write.
std::optional<ExportScene> buildExportScene(const BuildingMesh& mesh, const Building& building,
                                            const MeshExportOptions& options, ExportGrouping grouping,
                                            std::string* error);

// "walls", "glass", "windows", ...: the suffix of a class node's name.
std::string_view classNodeSuffix(MeshClass meshClass);

}  // namespace libfloor
