// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The caption under a navigation picture: a title line and a legend of coloured swatches that
// wraps to the picture's width, so that narrow floors do not cut it off.

#include <string>
#include <vector>

namespace libfloor::detail {

struct LegendEntry {
    std::string colour;  // "#rrggbb"
    std::string label;
    bool ring = false;   // drawn as a ringed dot (estimated doors) instead of a square
};

struct SvgCaption {
    std::string svg;      // elements to append inside the <svg>
    double height = 0.0;  // pixels below `top` that the caption takes
};

SvgCaption svgCaption(const std::string& title, const std::vector<LegendEntry>& entries, double top, double width);

// A label centred at x, kept inside [0, width] by a rough width estimate, with a white halo.
std::string svgLabel(const std::string& text, double x, double y, double width, const std::string& colour);

std::string svgEscaped(const std::string& text);

}  // namespace libfloor::detail
