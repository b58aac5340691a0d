// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The 3D building: walls with door and window cutouts (thesis vertical-slice scheme), floor
// slabs with holes, stairs as tread boxes, escalators and elevator shafts. Closed, consistently
// oriented (outward normals) triangle meshes, one part per element, in the building frame
// (z up, metres, absolute z = floor elevation + floor-local z).

#include <libfloor/diagnostics.hpp>
#include <libfloor/geometry/building_geometry.hpp>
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
    // Keep tops out of the plane of a slab's top where the slab covers them (viewers z-fight
    // there): a wall whose top lands in a slab (slab bottom < top <= walking surface) stops at
    // the slab's bottom, a tread or landing leaves out what the slab at its level covers. Off
    // only to compare with the plain rule.
    bool clearOfSlabTops = true;
};

struct BuildingMesh {
    std::vector<MeshPart> parts;            // floors in model order; inside a floor: walls, slabs, stairs, ...
    std::vector<Diagnostic> diagnostics;
};

// Wall tops: a wall rises from its floor's elevation to its height (the floor's by default), which
// for the default height is exactly the next floor's walking surface, the top face of that
// floor's slab. With clearOfSlabTops such a top (any top within (slab bottom, slab top] of
// some floor) stops at the slab's bottom instead, for the whole wall, when the slab covers any
// part of the wall's footprint; a wall the slab does not reach (under an atrium, outside a smaller
// upper floor) keeps its height, and nothing is ever raised. A partly covered wall loses up to one
// slab thickness beyond the slab's edge too: splitting its top along the slab outline would give
// slivers and near-touching vertices the slice scheme of the walls cannot take, and the step
// shows as the slab's edge face above. Walls of different floors that stand in one place at the
// same heights (an upper wing's walls running into the main hall's) would share volume and so
// top and side faces: the later floor's wall gives way, its footprint minus the earlier floors'
// (cleaned like the joins of one floor; a wall left with nothing is reported as wall-covered).
// Only the mesh changes: the model's wall heights (Wi-Fi models, navigation) stay as they are.
//
// Part order: per floor (model order) each wall (one part for all its footprint pieces), then its
// door leaves and window panes, then the floor's slab, then the stairs whose lower floor it is,
// then the elevators whose lowest floor it is. Walls with openings follow the thesis's slice
// scheme and so have T-junctions (a vertex of one face on an edge of the next); everything else
// is closed with every edge shared by exactly two triangles. Stair treads are separate boxes
// (8 vertices, 12 triangles each) inside the stair's part.
//
// The walls are `geometry`'s footprints (computeBuildingGeometry of this building, whose
// diagnostics the mesh repeats; another building's throws std::invalid_argument); the overload
// without it computes them.
BuildingMesh buildBuildingMesh(const Building& building, const BuildingGeometry& geometry, const GeometryOptions& options = {});
BuildingMesh buildBuildingMesh(const Building& building, const GeometryOptions& options = {});

std::string_view toString(MeshClass meshClass);

}  // namespace libfloor
