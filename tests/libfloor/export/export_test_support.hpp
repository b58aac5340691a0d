// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Small buildings and meshes built by hand, and file helpers, for the export tests.

#include <libfloor/geometry/building_mesh.hpp>
#include <libfloor/model/building.hpp>

#include <filesystem>
#include <string>

namespace libfloor::testing {

// An axis-aligned box as a closed mesh part: 8 vertices, 12 counter-clockwise triangles.
MeshPart boxPart(const std::string& floorId, MeshClass meshClass, const std::string& elementId,
                 WallMaterial material, Vec3 low, Vec3 high);

// Two floors "ground" (elevation 0) and "first" (elevation 3), no elements.
Building twoFloorBuilding();

// Concrete wall, glass wall, door, slab and stair on "ground", a brick wall on "first".
BuildingMesh handBuiltMesh();

// A fresh, empty directory under the build tree for one test.
std::filesystem::path scratchDirectory(const std::string& name);

std::string readBytes(const std::filesystem::path& path);

}  // namespace libfloor::testing

namespace libfloor::testing {

// One floor "ground" of 20 x 12 m with every kind of element the plan draws: an outdoor
// terrace, a shaft cut out, rooms (one not walkable, names with XML specials and UTF-8), walls
// of several materials with every door kind and windows, a stair, an escalator, a ramp, an
// elevator, points of interest, an access point and a beacon.
Building planTestBuilding();

}  // namespace libfloor::testing
