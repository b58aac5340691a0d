// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// What the planning pictures (the accuracy map, the survey map) share: the frame a floor is drawn
// in, and the colour scale's blend between four stops.

#include <libfloor/io/svg_document.hpp>
#include <libfloor/plan/accuracy_map.hpp>

#include <libfloor_rt/map_bundle.hpp>

#include <array>
#include <cstdint>
#include <functional>
#include <string>

namespace libfloor {

// The floor's mesh and walls scaled to pixels, below a header for the title and figures and
// above a legend.
struct PlanPictureFrame {
    static constexpr double kMarginPx = 20.0;
    static constexpr double kHeaderPx = 44.0;
    static constexpr double kLegendPx = 74.0;
    // Wide enough for the title, the figures line and the legend on a small floor.
    static constexpr double kMinWidthPx = 560.0;

    double minX = 0.0, maxY = 0.0;  // metres at the plan's left and top edges
    double scale = 1.0;             // pixels per metre
    double width = 0.0, height = 0.0;

    double x(double metres) const { return kMarginPx + (metres - minX) * scale; }
    double y(double metres) const { return kHeaderPx + kMarginPx + (maxY - metres) * scale; }
};

PlanPictureFrame planPictureFrame(const rt::MapBundle& bundle, const AccuracyModel& model, std::uint16_t floor,
                                  double pixelsPerMetre);

// The floor's mesh triangles, each filled with fillOf(triangle), then its walls over them.
void drawFloorTrianglesAndWalls(SvgDocument& svg, const rt::MapBundle& bundle, const AccuracyModel& model, std::uint16_t floor,
                                const PlanPictureFrame& frame, const std::function<std::string(std::size_t)>& fillOf);

// "#rrggbb" at `fraction` (already within [0, 1]) of the way through the four stops.
std::string blendedColour(const std::array<std::array<double, 3>, 4>& stops, double fraction);

}  // namespace libfloor
