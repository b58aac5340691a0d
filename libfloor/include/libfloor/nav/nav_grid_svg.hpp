// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// A picture of one floor of the navigation grid: vertices as dots coloured by surface class
// (doors stand out; estimated doors get a ring), planar edges as thin lines, optionally the
// walkable regions underneath; elevator cabins outlined and labelled with the floors they link,
// stair vertices of the floor below that join this one drawn faint, and a caption with the
// vertex count, the spacing and a legend. For looking at a grid, not for print.

#include <libfloor/nav/nav_grid.hpp>

#include <string>

namespace libfloor {

enum class NavGridColouring {
    SurfaceClass,  // floor blue, door magenta, stair orange, landing ochre, elevator purple, outdoor green
    Importance,    // (3.30): dark red near walls to pale yellow far from them
};

struct NavGridSvgOptions {
    double pixelsPerMetre = 40.0;
    bool drawEdges = true;
    NavGridColouring colouring = NavGridColouring::SurfaceClass;
    const WalkableSurface* surface = nullptr;  // when set, its regions of the floor are drawn underneath
};

// Vertices with floorIndex of `floorId` (stairs with their lower floor), without the levels
// between floors of an elevator shaft. An unknown floor id gives a picture that says so.
std::string renderNavGridSvg(const NavGrid& grid, const std::string& floorId, const NavGridSvgOptions& options = {});

}  // namespace libfloor
