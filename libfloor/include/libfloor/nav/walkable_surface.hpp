// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Step 1 of both spatial models (thesis 3.5 and 3.6): where a pedestrian can stand. Per floor,
// the slab area minus walls (with their thickness), non-walkable rooms and elevator shafts,
// eroded by a clearance radius, with door openings kept passable; plus the sloped surfaces of
// stairs, ramps and escalators, and the elevator cabins as their own regions. Regions of one
// floor do not overlap in 2D, and nothing is kept under a stair where the headroom is too low.

#include <libfloor/diagnostics.hpp>
#include <libfloor/geometry/building_geometry.hpp>
#include <libfloor/model/building.hpp>
#include <libfloor/work_progress.hpp>

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace libfloor {

struct PolygonWithHoles {
    std::vector<Vec2> outer;               // counter-clockwise
    std::vector<std::vector<Vec2>> holes;  // clockwise
};

// The semantic class of walkable ground: exactly one per region (and so per mesh triangle).
enum class SurfaceClass : std::uint8_t {
    Floor = 0,
    Stair = 1,     // sloped part of a stair (treads)
    Landing = 2,   // flat part of a stair between two sloped quads
    Door = 3,      // the opening of a door through its wall
    Outdoor = 4,   // floor polygon marked outdoor
    Elevator = 5,  // the cabin area inside a shaft, on each floor it serves
    Escalator = 6,
    Ramp = 7,
};

struct SurfaceRegion {
    std::string floorId;    // the floor it belongs to (stairs, ramps, escalators: their lower floor)
    SurfaceClass surfaceClass = SurfaceClass::Floor;
    std::string elementId;  // the floor polygon, door, stair, elevator ... it came from
    PolygonWithHoles area;  // 2D, building frame
    double z = 0.0;         // absolute height of a flat region
    // Sloped regions (stair quads, ramps, escalators): the quad's corners with absolute z, in
    // order around the quad; the height inside is the bilinear interpolation over the quad.
    std::optional<std::array<Vec3, 4>> slope;
};

struct WalkableSurfaceOptions {
    double clearance = 0.25;      // erosion radius away from walls and obstacles, metres
    double minDoorWidth = 0.7;    // doors at least this wide stay passable after erosion
    double headroom = 2.0;        // minimum clear height above walkable ground (under stairs)
};

// Where a stair, ramp or escalator meets a floor: its first quad's start edge (on the lower
// floor) or its last quad's end edge (on the upper floor). The navigation mesh joins the two
// surfaces edge to edge along it.
struct SurfaceJoint {
    std::string elementId;  // the stair
    std::string floorId;    // the floor it meets there
    Vec2 a;                 // the edge, building frame
    Vec2 b;
    double z = 0.0;         // absolute height of the edge
    bool connected = false; // some walkable ground of that floor touches the edge
};

struct WalkableSurface {
    std::vector<SurfaceRegion> regions;    // floors in model order; per floor: floor, doors, stairs, elevators
    std::vector<SurfaceJoint> joints;      // two per stair (lower end, upper end), in stair order
    std::vector<Diagnostic> diagnostics;   // e.g. a door narrower than the clearance allows, a stair that joins nothing
};

// Guarantees of computeWalkableSurface beyond the above:
// - Input corners (slab, rooms, shafts, wall footprints, stair quads) are snapped to a 1 µm grid
//   first, so that coordinates meant to be equal but computed apart join exactly.
// - Boundaries shared by two regions (of one floor, or a stair's upper end and its upper floor)
//   carry the same vertices on both sides, so a triangulation can join them without T-junctions.
// - Erosion: everything closer than `clearance` to a wall footprint, a non-walkable room, an
//   elevator shaft the floor is not served by, or the edge of the slab is removed (Minkowski sum
//   with a circumscribed octagon, so the clearance is at least `clearance` everywhere). Stair
//   openings in a slab do not erode the floor around them, so a stair's end meets the floor; nor
//   do the shafts of elevators stopping at the floor, so a cabin meets the floor on every side
//   without a wall (a shaft drawn without walls is entered from anywhere, a walled one through
//   its doors).
// - A door of width >= minDoorWidth becomes a Door region: its opening (the door width along the
//   wall, the wall thickness plus `clearance` and 1 cm on both sides across it) minus what the
//   eroded floor already covers, so it bridges the eroded gap exactly. Narrower doors stay
//   closed (diagnostic "door-too-narrow").
// - The floor under a stair (its lower floor) is given to the stair. Any other floor loses the
//   part of a stair's footprint where the stair is less than `headroom` above or below it.

// Steps: the stairs' quads; per floor the slab, its obstacles, the stair cuts, the erosion, the
// door openings, then the floor, door, stair and cabin regions; the stair joints; the shared
// boundaries. The walls are `geometry`'s footprints (computeBuildingGeometry of this building;
// another building's throws std::invalid_argument); the overload without it computes them.
// `progress` gets a checkpoint per floor and, within a floor, after the erosion, per wall with
// doors and per floor polygon (where the Booleans spend their time); a stop throws WorkCancelled.
WalkableSurface computeWalkableSurface(const Building& building, const BuildingGeometry& geometry,
                                       const WalkableSurfaceOptions& options = {}, const WorkProgress& progress = {});
WalkableSurface computeWalkableSurface(const Building& building, const WalkableSurfaceOptions& options = {},
                                       const WorkProgress& progress = {});

// Absolute height of a region at a 2D point inside it (bilinear on sloped quads).
double surfaceHeightAt(const SurfaceRegion& region, Vec2 point);

std::string_view toString(SurfaceClass surfaceClass);

}  // namespace libfloor
