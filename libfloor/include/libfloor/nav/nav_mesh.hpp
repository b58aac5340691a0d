// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The navigation mesh (thesis 3.6): a constrained Delaunay triangulation of the walkable
// surface, refined so that no edge is longer than `maxEdgeLength` (Wi-Fi values stored at the
// vertices interpolate well) and no angle is smaller than about 20.7°. Exceptions to the angle
// bound: where two constrained input edges meet at less than 60°, Delaunay refinement cannot
// remove small angles next to that corner (the triangles there keep the input angle); such
// triangles are listed in `NavMesh::smallAngleTriangles`.
//
// Each triangle has one surface class and the id of the element it came from. Adjacency is by
// shared edges in 3D: a stair's triangles share welded vertices with both floors at its ends
// (refinement points on the shared edge are put on both sides, so there are no T-junctions), and
// a floor next to a stair's side is not adjacent to it. Elevators are explicit links between
// their cabin triangles on each floor served. The records are those the runtime maps in place
// (libfloor_rt/nav_mesh.hpp).

#include <libfloor/diagnostics.hpp>
#include <libfloor/model/building.hpp>
#include <libfloor/nav/walkable_surface.hpp>

#include <libfloor_rt/nav_mesh.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace libfloor {

struct NavMeshOptions {
    double maxEdgeLength = 2.0;  // metres
    double shapeBound = 0.125;   // CGAL's bound on sin²(smallest angle): 0.125 is 20.7°
};

struct NavMesh {
    std::vector<std::string> floorIds;    // index = NavTriangle::floor (the building's floor order)
    std::vector<std::string> elementIds;  // index = NavTriangle::element, NavElevatorStop::element
    std::vector<rt::NavVertex> vertices;
    std::vector<rt::NavTriangle> triangles;       // per floor in model order, by region
    std::vector<rt::NavElevatorStop> elevatorStops;
    std::vector<std::uint32_t> cabinTriangles;
    std::vector<std::uint32_t> smallAngleTriangles;  // below the angle bound at a small input angle
    std::vector<Diagnostic> diagnostics;

    rt::NavMeshView view() const;
};

// `progress` gets a checkpoint per floor of each step (constraints, refinement, triangles); a stop
// throws WorkCancelled (walkable_surface.hpp includes work_progress.hpp).
NavMesh buildNavMesh(const Building& building, const WalkableSurface& surface, const NavMeshOptions& options = {},
                     const WorkProgress& progress = {});

// The smallest interior angle of a triangle in 2D, degrees.
double smallestAngleDegrees(const NavMesh& mesh, std::uint32_t triangle);

}  // namespace libfloor
