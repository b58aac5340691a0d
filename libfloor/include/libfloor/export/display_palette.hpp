// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The colours exports draw with: one fixed look per wall material and per mesh class, shared
// by the 3D export and the 2D render so that a glass wall looks the same in both.

#include <libfloor/geometry/building_mesh.hpp>
#include <libfloor/model/building.hpp>

#include <string>
#include <string_view>

namespace libfloor {

// 8-bit sRGB, as written in SVG and as people pick colours.
struct SrgbColour {
    int red = 0;
    int green = 0;
    int blue = 0;
};

struct DisplayMaterial {
    std::string_view name;  // stable, kebab-case: "concrete", "metallized-glass", "slab", ...
    SrgbColour colour;
    double opacity = 1.0;   // below 1: drawn with alpha blending
    double metallic = 0.0;  // glTF metallic-roughness parameters
    double roughness = 0.9;
};

DisplayMaterial displayMaterial(WallMaterial material);

// Walls, glass walls and windows take the part's material; the other classes have one look each.
DisplayMaterial displayMaterial(MeshClass meshClass, WallMaterial material);

// "#rrggbb"
std::string toHex(SrgbColour colour);

// One channel, 0..1 sRGB to linear light (glTF stores base colours linear).
double srgbToLinear(double channel);

}  // namespace libfloor
