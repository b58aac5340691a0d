// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Importer for an architect's CAD plan in ASCII DXF (R12 or R2000 and later), read with dxflib.
// A layers mapping says what each layer's entities are (wall, door, window, room, corridor,
// stair, elevator, furniture, outline, ignore: the vocabulary of `import geojson --mapping`).
// docs/mapcompiler.md ("import dxf") describes it for users.

#include <libfloor/import/ilc_import.hpp>  // ImportResult

#include <string>

namespace libfloor {

struct DxfImportOptions {
    std::string buildingName;     // empty: the file name without ".dxf"
    std::string layersFile;       // the layers mapping (required): {"layers": {"A-WALL": "wall", ...}}
    double floorHeight = 4.0;     // the height of the one floor F0 a drawing gives
    WallMaterial wallMaterial = WallMaterial::Drywall;
    double wallThickness = 0.1;   // walls drawn as lines (centre lines), and the depth of door blocks
    double doorTolerance = 0.3;   // metres an opening may lie off the wall it is placed on
    double snapTolerance = 0.02;  // m: corners closer than this become one point (0: none)
};

// The drawing's model space (ENTITIES) becomes floor F0, in metres: coordinates times the unit
// that the header's $INSUNITS names (1 inch, 2 foot, 4 mm, 5 cm, 6 m, 14 dm); a drawing without
// $INSUNITS or with another unit gives an error. Entities read: LINE, ARC (flattened to chords
// of at most 10°), CIRCLE (a 36-gon), LWPOLYLINE and POLYLINE (bulges flattened like arcs; closed
// ones, by flag or by a last vertex on the first, are polygons) and INSERT of a block on a door
// or window layer: the block's extent along its own x axis, at y = 0, placed by the insertion
// point, scale and rotation, is the opening. By their layer's role: wall lines → centre-line
// walls of the wall thickness, closed wall polylines up to 1 m across → walls as thick as they
// are (wider ones: their edges become walls); closed polylines and circles → rooms, corridors,
// furniture, outlines, stairs, elevators, doors and windows exactly as `import geojson --mapping`
// maps polygons (role_mapping.hpp). Every note names the entity (type, handle, layer, line).
// Layers the mapping does not name are reported (dxf-unmapped-layer, one per layer) and left out.
// The building is set only when there are no errors.
ImportResult importDxf(const std::string& path, const DxfImportOptions& options);

}  // namespace libfloor
