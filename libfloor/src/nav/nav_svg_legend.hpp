// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The caption under a navigation picture: a title line and a legend of coloured swatches that
// wraps to the picture's width, so that narrow floors do not cut it off.

#include <libfloor/io/svg_document.hpp>

#include <string>
#include <vector>

namespace libfloor::detail {

struct LegendEntry {
    std::string colour;  // "#rrggbb"
    std::string label;
    bool ring = false;   // drawn as a ringed dot (estimated doors) instead of a square
};

// Draws the caption from `top` down; returns the height in pixels it takes.
double svgCaption(SvgDocument& svg, const std::string& title, const std::vector<LegendEntry>& entries, double top, double width);

// A label centred at x, kept inside [0, width] by a rough width estimate, with a white halo.
void svgLabel(SvgDocument& svg, const std::string& text, double x, double y, double width, const std::string& colour);

// Picture coordinates to 0.01 px.
std::string svgNumber(double value);

}  // namespace libfloor::detail
