// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The navigation grid (thesis 3.5, Algorithm G, Fig. 3.13): a graph of walkable positions at
// (n·gs, m·gs) with edges to the adjacent positions that can be walked to in a straight line.
// Built from the walkable surface, stored in the runtime's records (libfloor_rt/nav_grid.hpp).
//
// Steps of buildNavGrid:
//  1. Floor vertices: every grid point inside a flat region (floor, door, outdoor, elevator cabin,
//     landing), z = the region's height. A point on a boundary shared by two regions belongs to
//     exactly one of them (half-open scanline rule), so shared boundaries leave no gap.
//  2. Stair, ramp and escalator vertices: the grid points inside the quad's 2D footprint, z from
//     surfaceHeightAt (bilinear), not rounded. Elevator vertices: above every grid point of the
//     cabin, one per level between two consecutive served floors, levels about gsz apart.
//  3. Duplicates (3.18): vertices of one grid point less than min(1 cm, gsz/4) apart in z are one;
//     the kept class is the first of door, floor, outdoor, elevator, landing, stair, escalator, ramp.
//  4. Headroom: a vertex of a flat region with a stair vertex less than `headroom` above or below
//     it at the same grid point is removed (the walkable surface normally did that already).
//  5. Edges: to the vertex in each of the 8 directions (3.17) whose z is nearest and within a
//     band (3.19): min(1 cm, gsz/4) between flat vertices, 1.25·slope·distance + that between a
//     stair vertex and anything (slope = the steepest edge of its quad); plus up and down within a
//     shaft column. "No obstacle in between": the segment must not leave the union of the level
//     groups of its two vertices (a floor's flat regions at one height; a stair's quads and
//     landings), tested against their outer boundaries (shared edges cancel).
//  6. Only the largest connected component is kept (ties: the one found first). A dropped piece of
//     1 m² or more is a warning "nav-grid-unreachable" naming the room it lies in (or its door,
//     stair or elevator); smaller pieces are summed per floor ("nav-grid-fragments").
//  7. Door flags: Door regions set kNavDoor. Where a floor has no Door region at all, doors are
//     estimated (thesis L5419–L5423): the grid points within doorRadius that are blocked on the
//     vertex's floor level have a 2D covariance whose eigenvalue ratio is at least doorEigenRatio
//     (a line of obstacles, not a blob), their centroid lies within doorRadius/3 of the vertex
//     (obstacles on both sides: inside the gap, not beside a wall), and the free width across the
//     passage grows by at least gs at doorRadius on both sides of it (a wall with space behind,
//     not a corridor, whose middle can look alike). 1.0 m sees past both jambs of doors up to
//     1.8 m; a 0.9 m gap in a 0.6 m band gives a ratio of ~14, so 8 leaves margin.
//  8. Importance (3.30), once: iota = max(importanceFloor, 1 - exp(-d²/(2 sigma²))) with d the 3D
//     distance to the nearest blocked grid position (a missing planar neighbour of an exterior
//     vertex), found by propagation along the edges. Unnormalised Gaussian (the [A] note on
//     (3.30)): iota -> 1 far from walls, never negative; since d >= gs near a wall, iota >= 0.12
//     at gs = 25 cm, sigma = 0.5 m, and the floor keeps (3.31) finite for any options.
//
// Determinism: every step iterates in region, row, column and z order; the result is a pure
// function of its inputs.

#include <libfloor/diagnostics.hpp>
#include <libfloor/model/building.hpp>
#include <libfloor/nav/walkable_surface.hpp>

#include <libfloor_rt/nav_grid.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace libfloor {

enum class DoorEstimation {
    Never,
    FloorsWithoutDoors,  // only on floors whose walkable surface has no Door region
    Always,              // also on floors with Door regions (adds kNavDoorEstimated flags)
};

struct NavGridOptions {
    // gs: 25 cm is what real deployments need (thesis L6211); coarser than ~60 cm misses doors.
    // A whole number of centimetres from 1 to 500, so vertex positions are exact in integer cm.
    double spacing = 0.25;
    // gsz: only elevators are sampled along z (stairs keep their exact height). 5 cm is well
    // below gs (thesis L5497–L5506: gsz << gs), gives elevator edges as short as planar ones are
    // long over 1/5 of gs, and costs ~60 levels per 3 m floor inside a small cabin only.
    double verticalSpacing = 0.05;
    double headroom = 2.0;         // as WalkableSurfaceOptions::headroom
    DoorEstimation doorEstimation = DoorEstimation::FloorsWithoutDoors;
    double doorRadius = 1.0;       // metres, the vicinity of the covariance estimate
    double doorEigenRatio = 8.0;   // larger / smaller eigenvalue for a door
    double importanceSigma = 0.5;  // sigma_wall of (3.30) (thesis: 0.5 m at gs = 20 cm)
    double importanceFloor = 0.01; // iota never drops below this
    std::uint64_t maxVertices = 50'000'000;  // refuse larger grids (about 2.5 GB while building)
};

// Owns the records a bundle stores; view() gives the runtime's spans over them.
struct NavGrid {
    rt::NavGridHeader header{};
    std::vector<rt::NavGridVertex> vertices;
    std::vector<std::uint32_t> neighbours;
    std::vector<std::uint32_t> rowStart;
    std::vector<std::string> floorIds;        // by NavGridVertex::floorIndex: the building's floors
    std::vector<std::uint32_t> sourceRegion;  // per vertex: index into WalkableSurface::regions
    std::vector<std::string> sourceElements;  // per region: its element id (for reports and tests)
    std::vector<Diagnostic> diagnostics;

    rt::NavGridView view() const;
    bool empty() const { return vertices.empty(); }
};

// Never throws for bad input: unusable options or regions give diagnostics naming the region's
// element and are left out; an error diagnostic means the grid is empty. `progress` gets a
// checkpoint per walkable region placed and after each step; a stop throws WorkCancelled.
NavGrid buildNavGrid(const Building& building, const WalkableSurface& surface, const NavGridOptions& options = {},
                     const WorkProgress& progress = {});

}  // namespace libfloor
