// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// A DXF drawing as dxflib delivers it, before any mapping: the header's $INSUNITS, the layer
// table, the blocks and the model-space entities, each entity with its type, handle, layer and
// the line of the file it starts on (from a scan of the file's group codes, as dxflib gives no
// line numbers).

#include "geojson_source.hpp"  // ImportLog

#include <libfloor/model/vec.hpp>

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace libfloor::dxf {

struct Entity {
    std::string type;    // "LINE", "ARC", "CIRCLE", "LWPOLYLINE", "POLYLINE", "INSERT"
    std::string handle;  // group code 5 as written; empty when the file gives none (R12)
    std::string layer;
    std::size_t line = 0;  // 1-based line of its "0" group code; 0 when unknown
    // In drawing units. Lines and arcs: an open polyline. Circles: a closed ring.
    std::vector<Vec2> points;
    bool closed = false;
    // INSERT only
    std::string block;
    Vec2 insertion;
    Vec2 scale{1.0, 1.0};
    double rotationDeg = 0.0;
};

struct Block {
    Vec2 base;
    std::vector<Entity> entities;  // in block coordinates (minus nothing: `base` is subtracted on use)
};

struct Drawing {
    std::optional<int> insUnits;          // $INSUNITS
    std::vector<std::string> layerTable;  // names in the LAYER table, in file order
    std::vector<Entity> entities;         // model space, in file order
    std::map<std::string, Block> blocks;
    std::vector<Entity> unread;           // model-space entities of other types (TEXT, HATCH, ...), no geometry
};

// Angular step of flattened arcs and bulges, degrees.
inline constexpr double kMaxArcStepDeg = 10.0;

// $INSUNITS → metres per drawing unit: 1 inch, 2 foot, 4 mm, 5 cm, 6 m, 14 dm; nullopt for the
// other codes (0 is unitless).
std::optional<double> metresPerUnit(int insUnits);
// "mm", "inch", ... for the codes metresPerUnit knows; empty for the others.
std::string unitName(int insUnits);

// Reads the file; nullopt after an error naming the file (missing, binary, no DXF sections).
std::optional<Drawing> readDrawing(const std::string& path, geojson::ImportLog& log);

// "LINE handle 2A on layer 'A-WALL' (line 57)"
std::string describe(const Entity& entity);

}  // namespace libfloor::dxf
