// SPDX-License-Identifier: GPL-3.0-or-later
#include <libfloor/geometry/building_mesh.hpp>

#include <libfloor/geometry/building_geometry.hpp>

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

// The absolute top of a wall after the slab rule (see building_mesh.hpp): lowered to the bottom
// of every slab whose band (bottom, top] the top lands in and which covers part of the wall;
// repeated, since a lowered top may land in another slab (split levels). Never raised, and kept
// when lowering would leave the wall no height.
double wallTopUnderSlabs(const std::vector<detail::SlabArea>& slabs, const std::vector<WallFootprint>& pieces,
                         double baseZ, double topZ) {
    constexpr double kLevelEpsilon = 1e-9;  // m: a top this close to a slab's top counts as on it
    double top = topZ;
    for (std::size_t round = 0; round < slabs.size(); ++round) {
        bool lowered = false;
        for (const detail::SlabArea& slab : slabs) {
            if (!(top > slab.bottomZ + kLevelEpsilon && top <= slab.topZ + kLevelEpsilon) ||
                !(slab.bottomZ > baseZ + kLevelEpsilon)) {
                continue;
            }
            for (const WallFootprint& piece : pieces) {
                if (detail::coveredArea(slab, piece.outline) > detail::kSliverArea) {
                    top = slab.bottomZ;
                    lowered = true;
                    break;
                }
            }
        }
        if (!lowered) {
            break;
        }
    }
    return top;
}

// Shafts pass through every slab between their bottom and top (not the one they stand on).
std::vector<detail::Ring> shaftHolesIn(const Floor& floor, const std::vector<std::optional<detail::ShaftSpan>>& shafts) {
    std::vector<detail::Ring> holes;
    for (const auto& span : shafts) {
        if (span && floor.elevation > span->bottomZ + 1e-9 && floor.elevation - floor.slabThickness < span->topZ - 1e-9) {
            holes.push_back(span->outline);
        }
    }
    return holes;
}

// A wall as the 3D model draws it.
struct DrawnWall {
    std::size_t wallIndex = 0;
    std::vector<WallFootprint> pieces;
    double baseZ = 0.0;  // absolute
    double topZ = 0.0;   // absolute, after the slab rule
};

bool boundsOverlap(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
    auto bounds = [](const std::vector<Vec2>& ring) {
        std::array<double, 4> box{ring[0].x, ring[0].y, ring[0].x, ring[0].y};
        for (const Vec2& p : ring) {
            box = {std::min(box[0], p.x), std::min(box[1], p.y), std::max(box[2], p.x), std::max(box[3], p.y)};
        }
        return box;
    };
    const auto p = bounds(a);
    const auto q = bounds(b);
    return p[0] < q[2] && q[0] < p[2] && p[1] < q[3] && q[1] < p[3];
}

// A floor's walls for the 3D model: tops after the slab rule, and without what walls of earlier
// floors take up at the same heights (the walls of an upper wing that run into the main hall's
// walls), so that two walls never share volume and with it top faces. Earlier floors win, as
// earlier walls do inside a floor.
std::vector<DrawnWall> drawnWalls(const Floor& floor, const std::string& floorPointer, const FloorFootprints& footprints,
                                  const std::vector<detail::SlabArea>& slabs, const std::vector<DrawnWall>& earlierFloors,
                                  const GeometryOptions& options, std::vector<Diagnostic>& diagnostics) {
    constexpr double kHeightEpsilon = 1e-9;  // m
    std::vector<DrawnWall> walls;
    for (std::size_t first = 0; first < footprints.walls.size();) {
        std::size_t last = first;
        while (last + 1 < footprints.walls.size() && footprints.walls[last + 1].wallIndex == footprints.walls[first].wallIndex) {
            ++last;
        }
        DrawnWall drawn;
        drawn.wallIndex = footprints.walls[first].wallIndex;
        drawn.pieces.assign(footprints.walls.begin() + static_cast<std::ptrdiff_t>(first),
                            footprints.walls.begin() + static_cast<std::ptrdiff_t>(last) + 1);
        drawn.baseZ = floor.elevation + footprints.walls[first].baseZ;
        drawn.topZ = floor.elevation + footprints.walls[first].topZ;
        if (options.clearOfSlabTops) {
            drawn.topZ = wallTopUnderSlabs(slabs, drawn.pieces, drawn.baseZ, drawn.topZ);
        }
        first = last + 1;

        const Wall& wall = floor.walls[drawn.wallIndex];
        std::vector<WallFootprint> kept;
        std::size_t slivers = 0;
        std::size_t broken = 0;
        for (const WallFootprint& piece : drawn.pieces) {
            std::vector<std::vector<Vec2>> clips;
            for (const DrawnWall& other : earlierFloors) {
                if (std::min(other.topZ, drawn.topZ) - std::max(other.baseZ, drawn.baseZ) <= kHeightEpsilon) {
                    continue;
                }
                for (const WallFootprint& otherPiece : other.pieces) {
                    if (boundsOverlap(piece.outline, otherPiece.outline) &&
                        detail::interiorsOverlap(piece.outline, otherPiece.outline)) {
                        clips.push_back(otherPiece.outline);
                    }
                }
            }
            if (clips.empty()) {
                kept.push_back(piece);
                continue;
            }
            FootprintRemainder remainder =
                subtractFromFootprint(piece.outline, clips, (wall.end - wall.start) * (1.0 / distance(wall.start, wall.end)));
            slivers += remainder.slivers;
            broken += remainder.broken;
            for (std::vector<Vec2>& outline : remainder.pieces) {
                WallFootprint rest = piece;
                rest.outline = std::move(outline);
                kept.push_back(std::move(rest));
            }
        }
        const std::string pointer = floorPointer + "/walls/" + std::to_string(drawn.wallIndex);
        if (broken > 0) {
            diagnostics.push_back({Severity::Warning, "wall-piece-invalid", wall.id, pointer, 0, 0,
                                   "part of wall '" + wall.id + "' left beside the walls of an earlier floor could not be made a simple polygon and is left out of the 3D model",
                                   "check the walls of the earlier floors beside it for points a fraction of a millimetre apart"});
        }
        if (kept.empty()) {
            diagnostics.push_back({Severity::Warning, "wall-covered", wall.id, pointer, 0, 0,
                                   "wall '" + wall.id + "' lies entirely inside walls of an earlier floor at the same heights and is left out of the 3D model",
                                   "delete the duplicate wall"});
            continue;
        }
        if (slivers > 0) {
            diagnostics.push_back({Severity::Info, "wall-sliver-dropped", wall.id, pointer, 0, 0,
                                   "slivers of wall '" + wall.id + "' left beside the walls of an earlier floor (under 0.01 mm²) are left out",
                                   ""});
        }
        drawn.pieces = std::move(kept);
        walls.push_back(std::move(drawn));
    }
    return walls;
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
    return buildBuildingMesh(building, computeBuildingGeometry(building), options);
}

BuildingMesh buildBuildingMesh(const Building& building, const BuildingGeometry& geometry, const GeometryOptions& options) {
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

    // Every slab first: the walls of a floor stop under the slabs of the floors above.
    std::vector<detail::SlabArea> slabs;
    for (std::size_t f = 0; f < building.floors.size(); ++f) {
        slabs.push_back(detail::computeSlabArea(building.floors[f], "/floors/" + std::to_string(f),
                                                shaftHolesIn(building.floors[f], shafts)));
    }

    std::vector<DrawnWall> earlierWalls;  // of the floors already done
    for (std::size_t f = 0; f < building.floors.size(); ++f) {
        const Floor& floor = building.floors[f];
        const std::string floorPointer = "/floors/" + std::to_string(f);
        const FloorFootprints& footprints = floorFootprints(geometry, building, f);
        diagnostics.insert(diagnostics.end(), footprints.diagnostics.begin(), footprints.diagnostics.end());
        const std::vector<DrawnWall> walls =
            drawnWalls(floor, floorPointer, footprints, slabs, earlierWalls, options, diagnostics);

        for (const DrawnWall& drawn : walls) {
            const std::size_t wallIndex = drawn.wallIndex;
            const Wall& wall = floor.walls[wallIndex];
            const std::string wallPointer = floorPointer + "/walls/" + std::to_string(wallIndex);
            const std::vector<PlacedOpening> openings = placeOpenings(wall, wallPointer, diagnostics);
            const double topZ = drawn.topZ;

            MeshPart part;
            part.floorId = floor.id;
            part.meshClass = isGlass(wall.material) ? MeshClass::Glass : MeshClass::Wall;
            part.elementId = wall.id;
            part.material = wall.material;
            MeshBuilder mesh(part);
            for (const WallFootprint& footprint : drawn.pieces) {
                detail::WallSolidInput input;
                input.outline = footprint.outline;
                input.axisOrigin = wall.start;
                input.axisDirection = (wall.end - wall.start) * (1.0 / distance(wall.start, wall.end));
                input.baseZ = floor.elevation + footprint.baseZ;
                input.topZ = topZ;
                for (const PlacedOpening& opening : openings) {
                    input.openings.push_back(opening.span);
                }
                mesh.beginSolid();
                detail::appendWallSolid(mesh, input);
            }
            result.parts.push_back(std::move(part));

            for (const PlacedOpening& opening : openings) {
                const double z0 = floor.elevation + opening.span.bottom;
                const double z1 = std::min(floor.elevation + opening.span.top, topZ);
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
        }
        earlierWalls.insert(earlierWalls.end(), walls.begin(), walls.end());

        diagnostics.insert(diagnostics.end(), slabs[f].diagnostics.begin(), slabs[f].diagnostics.end());
        MeshPart slab = detail::buildSlab(floor, slabs[f]);
        if (!slab.triangles.empty()) {
            result.parts.push_back(std::move(slab));
        }

        for (std::size_t s = 0; s < building.stairs.size(); ++s) {
            const Stair& stair = building.stairs[s];
            if (stair.lowerFloor != floor.id) {
                continue;
            }
            MeshPart part = detail::buildStair(stair, "/stairs/" + std::to_string(s), floor.elevation, options,
                                               options.clearOfSlabTops ? slabs : std::vector<detail::SlabArea>{},
                                               diagnostics);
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
