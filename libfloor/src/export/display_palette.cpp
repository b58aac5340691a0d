// SPDX-License-Identifier: GPL-3.0-or-later
#include <libfloor/export/display_palette.hpp>

#include <libfloor/model/enum_names.hpp>

#include <cmath>
#include <cstdio>

namespace libfloor {

DisplayMaterial displayMaterial(WallMaterial material) {
    const std::string_view name = toString(material);
    switch (material) {
        case WallMaterial::Concrete: return {name, {167, 169, 172}, 1.0, 0.0, 0.9};
        case WallMaterial::Brick: return {name, {181, 86, 60}, 1.0, 0.0, 0.85};
        case WallMaterial::Drywall: return {name, {232, 228, 218}, 1.0, 0.0, 0.9};
        case WallMaterial::Wood: return {name, {160, 112, 74}, 1.0, 0.0, 0.7};
        // Glass is see-through in 3D; the metallized kind is darker and reflective.
        case WallMaterial::Glass: return {name, {159, 211, 230}, 0.35, 0.0, 0.05};
        case WallMaterial::MetallizedGlass: return {name, {111, 143, 163}, 0.55, 0.6, 0.15};
        case WallMaterial::Metal: return {name, {125, 133, 144}, 1.0, 0.9, 0.35};
        case WallMaterial::Unknown: break;
    }
    return {toString(WallMaterial::Unknown), {140, 140, 140}, 1.0, 0.0, 0.9};
}

DisplayMaterial displayMaterial(MeshClass meshClass, WallMaterial material) {
    switch (meshClass) {
        case MeshClass::Wall:
        case MeshClass::Glass:
        case MeshClass::Window: return displayMaterial(material);
        case MeshClass::Door: return {"door", {139, 90, 43}, 1.0, 0.0, 0.6};
        case MeshClass::Slab: return {"slab", {217, 212, 199}, 1.0, 0.0, 0.95};
        case MeshClass::Stair: return {"stair", {201, 166, 107}, 1.0, 0.0, 0.8};
        case MeshClass::Escalator: return {"escalator", {110, 123, 139}, 1.0, 0.7, 0.4};
        case MeshClass::Elevator: return {"elevator", {91, 127, 166}, 1.0, 0.3, 0.5};
    }
    return displayMaterial(material);
}

std::string toHex(SrgbColour colour) {
    char text[8];
    std::snprintf(text, sizeof text, "#%02x%02x%02x", colour.red & 0xff, colour.green & 0xff,
                  colour.blue & 0xff);
    return text;
}

double srgbToLinear(double channel) {
    // The sRGB transfer function (IEC 61966-2-1).
    return channel <= 0.04045 ? channel / 12.92 : std::pow((channel + 0.055) / 1.055, 2.4);
}

}  // namespace libfloor
