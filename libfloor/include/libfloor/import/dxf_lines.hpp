// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// A DXF drawing as lines, for showing it rather than importing it: the editor draws it behind a
// floor as a background layer, placed and calibrated like a plan image (docs/editor.md). It
// reads the file with the same reader as `import dxf` (dxflib) and needs no layers mapping.

#include <libfloor/diagnostics.hpp>
#include <libfloor/model/vec.hpp>

#include <optional>
#include <string>
#include <vector>

namespace libfloor {

struct DxfLineDrawing {
    // Every LINE, ARC (chords of at most 10°), CIRCLE (a 36-gon), LWPOLYLINE and POLYLINE of the
    // model space, on every layer, and those of each inserted block, placed by the INSERT's point,
    // scale and rotation (blocks inside blocks too, 16 deep). Metres, in the drawing's own frame;
    // a closed shape ends on its first point.
    std::vector<std::vector<Vec2>> polylines;
    Vec2 min;  // the extent of all the points, metres
    Vec2 max;
    // The unit $INSUNITS names ("mm", "cm", "m", "dm", "inch", "foot"); empty when the header
    // names none or another one: drawing units are then taken as metres (a dxf-units warning).
    std::string units;
};

struct DxfLinesResult {
    std::optional<DxfLineDrawing> drawing;  // set unless there is an error
    std::vector<Diagnostic> diagnostics;    // errors: io, dxf-binary, dxf-syntax, dxf-empty (no lines);
                                            // warnings: dxf-units, dxf-missing-block, dxf-nested-insert
};

DxfLinesResult readDxfLines(const std::string& path);

}  // namespace libfloor
