// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The 3D building: walls with door and window cutouts (thesis vertical-slice scheme), floor
// slabs with holes, stairs as tread boxes, escalators and elevator shafts. Closed, consistently
// oriented (outward normals) triangle meshes, one part per element, in the building frame
// (z up, metres, absolute z = floor elevation + floor-local z).

#include <libfloor/diagnostics.hpp>
#include <libfloor/model/building.hpp>

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace libfloor {

enum class MeshClass {
    Wall,      // opaque walls, partitions, handrails, pillars
    Glass,     // walls of glass or metallized glass
    Window,    // the glazing of window openings
    Door,      // door leaves (thin panels in the opening)
    Slab,      // floor slabs
    Stair,     // stair treads and ramps
    Escalator,
    Elevator,  // elevator shafts
};

struct MeshPart {
    std::string floorId;    // the floor it is drawn with (a stair: its lower floor)
    MeshClass meshClass = MeshClass::Wall;
    std::string elementId;  // the model element it came from
    WallMaterial material = WallMaterial::Concrete;
    std::vector<Vec3> vertices;
    std::vector<std::array<std::uint32_t, 3>> triangles;  // counter-clockwise seen from outside
};

struct GeometryOptions {
    bool doorLeaves = true;        // add a thin panel for swing/sliding doors (display only)
    bool windowGlazing = true;     // add a glass pane in window openings (display only)
    double glazingThickness = 0.01;
    double doorLeafThickness = 0.04;
    double stairSlabThickness = 0.15;     // landings and ramps: below their walking surface
    double escalatorDepth = 1.0;          // the truss under an escalator's steps
    double elevatorWallThickness = 0.1;   // shaft walls, floor and roof of the hollow shaft box
};

struct BuildingMesh {
    std::vector<MeshPart> parts;            // floors in model order; inside a floor: walls, slabs, stairs, ...
    std::vector<Diagnostic> diagnostics;
};

// Part order: per floor (model order) each wall (one part for all its footprint pieces), then its
// door leaves and window panes, then the floor's slab, then the stairs whose lower floor it is,
// then the elevators whose lowest floor it is. Walls with openings follow the thesis's slice
// scheme and so have T-junctions (a vertex of one face on an edge of the next); everything else
// is closed with every edge shared by exactly two triangles. Stair treads are separate boxes
// (8 vertices, 12 triangles each) inside the stair's part.
BuildingMesh buildBuildingMesh(const Building& building, const GeometryOptions& options = {});

std::string_view toString(MeshClass meshClass);

}  // namespace libfloor
