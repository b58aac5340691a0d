// SPDX-License-Identifier: GPL-3.0-or-later
#include <libfloor/geometry/building_mesh.hpp>

#include <libfloor/geometry/wall_footprints.hpp>

#include "geometry/elevator_mesh.hpp"
#include "geometry/mesh_builder.hpp"
#include "geometry/slab_mesh.hpp"
#include "geometry/stair_mesh.hpp"
#include "geometry/wall_solid.hpp"

#include <algorithm>
#include <cmath>

namespace libfloor {
namespace {

using detail::MeshBuilder;
using detail::WallOpening;

// An opening of the model on its wall's axis, with where it came from.
struct PlacedOpening {
    WallOpening span;
    const Door* door = nullptr;
    const Window* window = nullptr;
};

// The wall's doors and windows along its axis: clamped to the wall, sorted, without overlaps.
std::vector<PlacedOpening> placeOpenings(const Wall& wall, const std::string& wallPointer,
                                         std::vector<Diagnostic>& diagnostics) {
    const double wallLength = distance(wall.start, wall.end);
    std::vector<PlacedOpening> openings;
    auto add = [&](const std::string& id, const std::string& pointer, double offset, double width, double bottom,
                   double top, const Door* door, const Window* window) {
        if (!std::isfinite(offset) || !std::isfinite(width) || !std::isfinite(bottom) || !std::isfinite(top) ||
            width <= 0.0 || top <= bottom) {
            diagnostics.push_back({Severity::Warning, "opening-bad-size", id, pointer, 0, 0,
                                   "opening '" + id + "' in wall '" + wall.id + "' has no positive width or height; it is not cut out",
                                   "give the opening a positive width and height"});
            return;
        }
        const double from = std::max(offset, 0.0);
        const double to = std::min(offset + width, wallLength);
        if (to - from < 1e-6) {
            diagnostics.push_back({Severity::Warning, "opening-outside-wall", id, pointer, 0, 0,
                                   "opening '" + id + "' lies outside wall '" + wall.id + "'; it is not cut out",
                                   "move the opening so that its offset and width fit the wall's length"});
            return;
        }
        if (from != offset || to != offset + width) {
            diagnostics.push_back({Severity::Warning, "opening-outside-wall", id, pointer, 0, 0,
                                   "opening '" + id + "' reaches beyond the ends of wall '" + wall.id + "'; it is cut at the wall's ends",
                                   "move the opening so that its offset and width fit the wall's length"});
        }
        openings.push_back({{from, to, std::max(bottom, 0.0), top}, door, window});
    };
    for (std::size_t i = 0; i < wall.doors.size(); ++i) {
        const Door& door = wall.doors[i];
        add(door.id, wallPointer + "/doors/" + std::to_string(i), door.offset, door.width, 0.0, door.height, &door,
            nullptr);
    }
    for (std::size_t i = 0; i < wall.windows.size(); ++i) {
        const Window& window = wall.windows[i];
        add(window.id, wallPointer + "/windows/" + std::to_string(i), window.offset, window.width, window.sill,
            window.sill + window.height, nullptr, &window);
    }
    std::stable_sort(openings.begin(), openings.end(),
                     [](const PlacedOpening& a, const PlacedOpening& b) { return a.span.from < b.span.from; });
    std::vector<PlacedOpening> kept;
    for (const PlacedOpening& opening : openings) {
        if (!kept.empty() && opening.span.from < kept.back().span.to - 1e-9) {
            const std::string& id = opening.door ? opening.door->id : opening.window->id;
            const std::string& other = kept.back().door ? kept.back().door->id : kept.back().window->id;
            diagnostics.push_back({Severity::Warning, "opening-overlap", id, wallPointer, 0, 0,
                                   "opening '" + id + "' overlaps opening '" + other + "' in wall '" + wall.id +
                                       "'; only the first is cut out",
                                   "openings of one wall must not overlap along the wall"});
            continue;
        }
        kept.push_back(opening);
    }
    return kept;
}

// A thin box centred on the wall's axis between two axis positions and two heights.
MeshPart panel(const Floor& floor, const Wall& wall, MeshClass meshClass, const std::string& id,
               WallMaterial material, double from, double to, double z0, double z1, double thickness) {
    MeshPart part;
    part.floorId = floor.id;
    part.meshClass = meshClass;
    part.elementId = id;
    part.material = material;
    const Vec2 along = (wall.end - wall.start) * (1.0 / distance(wall.start, wall.end));
    const Vec2 across = perpendicularLeft(along) * (0.5 * thickness);
    const Vec2 a = wall.start + along * from;
    const Vec2 b = wall.start + along * to;
    const std::array<Vec2, 4> corners{a - across, b - across, b + across, a + across};
    auto at = [](Vec2 p, double z) { return Vec3{p.x, p.y, z}; };
    MeshBuilder mesh(part);
    mesh.hexahedron({at(corners[0], z0), at(corners[1], z0), at(corners[2], z0), at(corners[3], z0)},
                    {at(corners[0], z1), at(corners[1], z1), at(corners[2], z1), at(corners[3], z1)});
    return part;
}

bool isGlass(WallMaterial material) {
    return material == WallMaterial::Glass || material == WallMaterial::MetallizedGlass;
}

}  // namespace

std::string_view toString(MeshClass meshClass) {
    switch (meshClass) {
        case MeshClass::Wall: return "wall";
        case MeshClass::Glass: return "glass";
        case MeshClass::Window: return "window";
        case MeshClass::Door: return "door";
        case MeshClass::Slab: return "slab";
        case MeshClass::Stair: return "stair";
        case MeshClass::Escalator: return "escalator";
        case MeshClass::Elevator: return "elevator";
    }
    return "wall";
}

BuildingMesh buildBuildingMesh(const Building& building, const GeometryOptions& options) {
    BuildingMesh result;
    auto& diagnostics = result.diagnostics;

    std::vector<std::optional<detail::ShaftSpan>> shafts;
    for (std::size_t e = 0; e < building.elevators.size(); ++e) {
        shafts.push_back(detail::shaftSpan(building, e, diagnostics));
    }
    for (std::size_t s = 0; s < building.stairs.size(); ++s) {
        if (findFloor(building, building.stairs[s].lowerFloor) == nullptr) {
            diagnostics.push_back({Severity::Warning, "stair-unknown-floor", building.stairs[s].id,
                                   "/stairs/" + std::to_string(s) + "/lowerFloor", 0, 0,
                                   "stair '" + building.stairs[s].id + "' starts on floor '" + building.stairs[s].lowerFloor +
                                       "', which does not exist; it is left out of the 3D model",
                                   "use the id of an existing floor"});
        }
    }

    for (std::size_t f = 0; f < building.floors.size(); ++f) {
        const Floor& floor = building.floors[f];
        const std::string floorPointer = "/floors/" + std::to_string(f);
        FloorFootprints footprints = computeWallFootprints(floor, floorPointer);
        diagnostics.insert(diagnostics.end(), footprints.diagnostics.begin(), footprints.diagnostics.end());

        for (std::size_t first = 0; first < footprints.walls.size();) {
            std::size_t last = first;
            while (last + 1 < footprints.walls.size() && footprints.walls[last + 1].wallIndex == footprints.walls[first].wallIndex) {
                ++last;
            }
            const std::size_t wallIndex = footprints.walls[first].wallIndex;
            const Wall& wall = floor.walls[wallIndex];
            const std::string wallPointer = floorPointer + "/walls/" + std::to_string(wallIndex);
            const std::vector<PlacedOpening> openings = placeOpenings(wall, wallPointer, diagnostics);

            MeshPart part;
            part.floorId = floor.id;
            part.meshClass = isGlass(wall.material) ? MeshClass::Glass : MeshClass::Wall;
            part.elementId = wall.id;
            part.material = wall.material;
            MeshBuilder mesh(part);
            const double wallTop = footprints.walls[first].topZ;
            for (std::size_t k = first; k <= last; ++k) {
                const WallFootprint& footprint = footprints.walls[k];
                detail::WallSolidInput input;
                input.outline = footprint.outline;
                input.axisOrigin = wall.start;
                input.axisDirection = (wall.end - wall.start) * (1.0 / distance(wall.start, wall.end));
                input.baseZ = floor.elevation + footprint.baseZ;
                input.topZ = floor.elevation + footprint.topZ;
                for (const PlacedOpening& opening : openings) {
                    input.openings.push_back(opening.span);
                }
                mesh.beginSolid();
                detail::appendWallSolid(mesh, input);
            }
            result.parts.push_back(std::move(part));

            for (const PlacedOpening& opening : openings) {
                const double z0 = floor.elevation + opening.span.bottom;
                const double z1 = floor.elevation + std::min(opening.span.top, wallTop);
                if (z1 <= z0) {
                    continue;
                }
                if (opening.door && options.doorLeaves && opening.door->kind != DoorKind::Opening &&
                    options.doorLeafThickness > 0.0) {
                    result.parts.push_back(panel(floor, wall, MeshClass::Door, opening.door->id, WallMaterial::Wood,
                                                 opening.span.from, opening.span.to, z0, z1, options.doorLeafThickness));
                }
                if (opening.window && options.windowGlazing && options.glazingThickness > 0.0) {
                    result.parts.push_back(panel(floor, wall, MeshClass::Window, opening.window->id,
                                                 opening.window->material, opening.span.from, opening.span.to, z0, z1,
                                                 options.glazingThickness));
                }
            }
            first = last + 1;
        }

        // Shafts pass through every slab between their bottom and top (not the one they stand on).
        std::vector<detail::Ring> shaftHoles;
        for (const auto& span : shafts) {
            if (span && floor.elevation > span->bottomZ + 1e-9 && floor.elevation - floor.slabThickness < span->topZ - 1e-9) {
                shaftHoles.push_back(span->outline);
            }
        }
        MeshPart slab = detail::buildSlab(floor, floorPointer, shaftHoles, diagnostics);
        if (!slab.triangles.empty()) {
            result.parts.push_back(std::move(slab));
        }

        for (std::size_t s = 0; s < building.stairs.size(); ++s) {
            const Stair& stair = building.stairs[s];
            if (stair.lowerFloor != floor.id) {
                continue;
            }
            MeshPart part = detail::buildStair(stair, "/stairs/" + std::to_string(s), floor.elevation, options, diagnostics);
            if (!part.triangles.empty()) {
                result.parts.push_back(std::move(part));
            }
        }
        for (std::size_t e = 0; e < building.elevators.size(); ++e) {
            if (shafts[e] && shafts[e]->lowestFloor == floor.id) {
                result.parts.push_back(detail::buildElevatorShaft(building.elevators[e], *shafts[e], options));
            }
        }
    }
    return result;
}

}  // namespace libfloor
