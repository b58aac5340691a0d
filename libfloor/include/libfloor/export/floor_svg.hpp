// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// A 2D plan of one floor as SVG: floor polygons, wall footprints coloured by material (with a
// legend), doors with their swing, windows, stairs, escalators, ramps, elevator shafts, rooms
// with their names, points of interest, access points and beacons, a scale bar and a north
// arrow. The building frame has y up; the drawing is flipped so that north-up plans look as
// drawn. Deterministic: the same building gives the same bytes.

#include <libfloor/diagnostics.hpp>
#include <libfloor/geometry/wall_footprints.hpp>
#include <libfloor/model/building.hpp>

#include <string>
#include <vector>

namespace libfloor {

struct SvgOptions {
    double pixelsPerMetre = 20.0;
    double marginMetres = 2.0;   // white space around the floor's content
    bool roomNames = true;
    bool pointsOfInterest = true;
    bool radio = true;           // access points and beacons with a known position on this floor
    bool references = false;     // reference measurement positions as small dots
    bool legend = true;          // wall materials and symbols, under the plan
};

// Returns the SVG document, or "" when `floorId` names no floor (then an "unknown-floor" error
// goes to `diagnostics`). Elements that cannot be drawn (non-finite coordinates, zero-length
// walls, walls whose joins failed) are left out or simplified with a warning naming their id and
// JSON pointer. Never throws.
std::string renderFloorSvg(const Building& building, const std::string& floorId,
                           const SvgOptions& options = {},
                           std::vector<Diagnostic>* diagnostics = nullptr);

// The same with the floor's walls already joined: `footprints` is computeWallFootprints of that
// floor (BuildingGeometry::floors[i] of a build, or the editor's joined walls), so they are not
// joined again; its diagnostics go to `diagnostics` as the walls' own would.
std::string renderFloorSvg(const Building& building, const std::string& floorId,
                           const FloorFootprints& footprints, const SvgOptions& options = {},
                           std::vector<Diagnostic>* diagnostics = nullptr);

}  // namespace libfloor
