// SPDX-License-Identifier: GPL-3.0-or-later
#include "export_scene.hpp"

#include <libfloor/export/display_palette.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

namespace libfloor {
namespace {

constexpr std::array<MeshClass, 8> kClassOrder{
    MeshClass::Wall, MeshClass::Glass, MeshClass::Window, MeshClass::Door,
    MeshClass::Slab, MeshClass::Stair, MeshClass::Escalator, MeshClass::Elevator};

void setError(std::string* error, std::string message) {
    if (error) *error = std::move(message);
}

std::string partName(const MeshPart& part, std::size_t index) {
    return "mesh part " + std::to_string(index) + " (element '" + part.elementId + "', " +
           std::string(classNodeSuffix(part.meshClass)) + ", floor '" + part.floorId + "')";
}

// Checks indices and coordinates, then splits the part into flat-shaded triangles.
std::optional<ExportMesh> flatShadedMesh(const MeshPart& part, std::size_t partIndex,
                                         std::string* error) {
    for (std::size_t v = 0; v < part.vertices.size(); ++v) {
        if (!isFinite(part.vertices[v])) {
            setError(error, partName(part, partIndex) + ": vertex " + std::to_string(v) +
                                " is not a finite number");
            return std::nullopt;
        }
    }
    ExportMesh out;
    out.name = part.elementId;
    out.positions.reserve(part.triangles.size() * 3);
    out.normals.reserve(part.triangles.size() * 3);
    for (std::size_t t = 0; t < part.triangles.size(); ++t) {
        const auto& triangle = part.triangles[t];
        for (const std::uint32_t index : triangle) {
            if (index >= part.vertices.size()) {
                setError(error, partName(part, partIndex) + ": triangle " + std::to_string(t) +
                                    " uses vertex " + std::to_string(index) + " but the part has " +
                                    std::to_string(part.vertices.size()) + " vertices");
                return std::nullopt;
            }
        }
        const Vec3 a = part.vertices[triangle[0]];
        const Vec3 b = part.vertices[triangle[1]];
        const Vec3 c = part.vertices[triangle[2]];
        const Vec3 n = cross(b - a, c - a);
        const double area2 = length(n);
        // Slivers give no visible surface and no unit normal (the validator insists on one).
        if (!(area2 > 1e-12)) continue;
        const auto normal = toYUp(n * (1.0 / area2));
        for (const Vec3& corner : {a, b, c}) {
            const auto p = toYUp(corner);
            out.positions.push_back({static_cast<float>(p[0]), static_cast<float>(p[1]),
                                     static_cast<float>(p[2])});
            out.normals.push_back({static_cast<float>(normal[0]), static_cast<float>(normal[1]),
                                   static_cast<float>(normal[2])});
        }
    }
    return out;
}

ExportMaterial toExportMaterial(const DisplayMaterial& display) {
    ExportMaterial material;
    material.name = std::string(display.name);
    const std::array<int, 3> channels{display.colour.red, display.colour.green, display.colour.blue};
    for (std::size_t i = 0; i < 3; ++i) {
        material.srgb[i] = channels[i] / 255.0;
        material.linear[i] = srgbToLinear(material.srgb[i]);
    }
    material.opacity = display.opacity;
    material.metallic = display.metallic;
    material.roughness = display.roughness;
    return material;
}

}  // namespace

std::array<double, 3> toYUp(Vec3 point) { return {point.x, point.z, -point.y}; }

std::string_view classNodeSuffix(MeshClass meshClass) {
    switch (meshClass) {
        case MeshClass::Wall: return "walls";
        case MeshClass::Glass: return "glass";
        case MeshClass::Window: return "windows";
        case MeshClass::Door: return "doors";
        case MeshClass::Slab: return "slabs";
        case MeshClass::Stair: return "stairs";
        case MeshClass::Escalator: return "escalators";
        case MeshClass::Elevator: return "elevators";
    }
    return "other";
}

std::optional<ExportScene> buildExportScene(const BuildingMesh& mesh, const Building& building,
                                            const MeshExportOptions& options, ExportGrouping grouping,
                                            std::string* error) {
    for (const std::string& floorId : options.floors) {
        if (!findFloor(building, floorId)) {
            setError(error, "floor '" + floorId + "' (selected for export) is not a floor of building '" +
                                building.id + "'");
            return std::nullopt;
        }
    }
    const auto selected = [&](const std::string& floorId) {
        return options.floors.empty() ||
               std::find(options.floors.begin(), options.floors.end(), floorId) != options.floors.end();
    };

    // Convert every selected part first, so that errors surface before anything is grouped.
    std::vector<std::pair<const MeshPart*, ExportMesh>> converted;
    for (std::size_t i = 0; i < mesh.parts.size(); ++i) {
        const MeshPart& part = mesh.parts[i];
        if (!findFloor(building, part.floorId)) {
            setError(error, partName(part, i) + ": the floor is not in building '" + building.id + "'");
            return std::nullopt;
        }
        if (!selected(part.floorId)) continue;
        auto flat = flatShadedMesh(part, i, error);
        if (!flat) return std::nullopt;
        if (flat->positions.empty()) continue;
        converted.emplace_back(&part, std::move(*flat));
    }
    if (converted.empty()) {
        setError(error, "nothing to export: the selected floors of building '" + building.id +
                            "' have no triangles");
        return std::nullopt;
    }

    // Materials sorted by name, so that their order does not depend on the order of the parts.
    std::map<std::string, ExportMaterial> used;
    const auto materialKey = [](const MeshPart& part) {
        return std::string(displayMaterial(part.meshClass, part.material).name);
    };
    for (const auto& [part, flat] : converted) {
        const DisplayMaterial display = displayMaterial(part->meshClass, part->material);
        used.emplace(std::string(display.name), toExportMaterial(display));
    }
    ExportScene scene;
    std::map<std::string, std::size_t> materialIndex;
    for (const auto& [name, material] : used) {
        materialIndex[name] = scene.materials.size();
        scene.materials.push_back(material);
    }

    scene.root.name = building.name.empty() ? building.id : building.name;
    for (const Floor& floor : building.floors) {
        if (!selected(floor.id)) continue;
        ExportNode floorNode{.name = "floor:" + floor.id, .meshes = {}, .children = {}};
        for (const MeshClass meshClass : kClassOrder) {
            ExportNode classNode{.name = floor.id + ":" + std::string(classNodeSuffix(meshClass)),
                                 .meshes = {}, .children = {}};
            if (grouping == ExportGrouping::PerElement) {
                std::map<std::string, std::size_t> elementNode;  // element id -> child index
                for (auto& [part, flat] : converted) {
                    if (part->floorId != floor.id || part->meshClass != meshClass) continue;
                    auto [it, inserted] = elementNode.emplace(part->elementId, classNode.children.size());
                    if (inserted)
                        classNode.children.push_back({.name = part->elementId, .meshes = {}, .children = {}});
                    flat.material = materialIndex.at(materialKey(*part));
                    classNode.children[it->second].meshes.push_back(std::move(flat));
                }
            } else {
                // Materials in name order (their index order), triangles in part order.
                std::map<std::size_t, ExportMesh> merged;
                for (auto& [part, flat] : converted) {
                    if (part->floorId != floor.id || part->meshClass != meshClass) continue;
                    const std::size_t material = materialIndex.at(materialKey(*part));
                    ExportMesh& target = merged[material];
                    target.material = material;
                    target.positions.insert(target.positions.end(), flat.positions.begin(), flat.positions.end());
                    target.normals.insert(target.normals.end(), flat.normals.begin(), flat.normals.end());
                }
                for (auto& [material, combined] : merged) {
                    combined.name = classNode.name + ":" + scene.materials[material].name;
                    classNode.children.push_back({.name = combined.name, .meshes = {}, .children = {}});
                    classNode.children.back().meshes.push_back(std::move(combined));
                }
            }
            if (!classNode.children.empty()) floorNode.children.push_back(std::move(classNode));
        }
        if (!floorNode.children.empty()) scene.root.children.push_back(std::move(floorNode));
    }
    return scene;
}

}  // namespace libfloor
