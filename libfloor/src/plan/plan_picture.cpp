// SPDX-License-Identifier: GPL-3.0-or-later
#include "plan_picture.hpp"

#include <libfloor/io/number_format.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace libfloor {

PlanPictureFrame planPictureFrame(const rt::MapBundle& bundle, const AccuracyModel& model, std::uint16_t floor,
                                  double pixelsPerMetre) {
    double minX = std::numeric_limits<double>::infinity(), minY = minX;
    double maxX = -minX, maxY = -minX;
    for (std::size_t t = 0; t < model.corners.size(); ++t) {
        if (model.floor[t] != floor) continue;
        for (std::uint32_t v : model.corners[t]) {
            minX = std::min(minX, model.vertex[v].x);
            maxX = std::max(maxX, model.vertex[v].x);
            minY = std::min(minY, model.vertex[v].y);
            maxY = std::max(maxY, model.vertex[v].y);
        }
    }
    for (const rt::DisplayWall& w : bundle.display().walls) {
        if (w.floor != floor) continue;
        minX = std::min({minX, double{w.x0}, double{w.x1}});
        maxX = std::max({maxX, double{w.x0}, double{w.x1}});
        minY = std::min({minY, double{w.y0}, double{w.y1}});
        maxY = std::max({maxY, double{w.y0}, double{w.y1}});
    }
    if (!std::isfinite(minX)) minX = minY = maxX = maxY = 0.0;
    using F = PlanPictureFrame;
    PlanPictureFrame frame;
    frame.minX = minX;
    frame.maxY = maxY;
    frame.scale = pixelsPerMetre;
    frame.width = std::max(F::kMinWidthPx, (maxX - minX) * pixelsPerMetre + 2 * F::kMarginPx);
    frame.height = (maxY - minY) * pixelsPerMetre + 2 * F::kMarginPx + F::kHeaderPx + F::kLegendPx;
    return frame;
}

void drawFloorTrianglesAndWalls(SvgDocument& svg, const rt::MapBundle& bundle, const AccuracyModel& model, std::uint16_t floor,
                                const PlanPictureFrame& frame, const std::function<std::string(std::size_t)>& fillOf) {
    auto px = [&](double x) { return formatNumber(frame.x(x), 1); };
    auto py = [&](double y) { return formatNumber(frame.y(y), 1); };
    svg.beginGroup({{"stroke-width", "0.4"}});
    for (std::size_t t = 0; t < model.corners.size(); ++t) {
        if (model.floor[t] != floor) continue;
        const std::string fill = fillOf(t);
        std::string points;
        for (int k = 0; k < 3; ++k) {
            const Vec2 p = model.vertex[model.corners[t][k]];
            points += (k ? " " : "") + px(p.x) + "," + py(p.y);
        }
        svg.element("polygon", {{"points", points}, {"fill", fill}, {"stroke", fill}});
    }
    svg.endGroup();
    svg.beginGroup({{"stroke", "#303030"}, {"stroke-width", "2"}, {"stroke-linecap", "round"}});
    for (const rt::DisplayWall& w : bundle.display().walls) {
        if (w.floor != floor) continue;
        svg.element("line", {{"x1", px(w.x0)}, {"y1", py(w.y0)}, {"x2", px(w.x1)}, {"y2", py(w.y1)}});
    }
    svg.endGroup();
}

std::string blendedColour(const std::array<std::array<double, 3>, 4>& stops, double fraction) {
    const double f = fraction * 3.0;
    const auto i = std::min(static_cast<std::size_t>(f), std::size_t{2});
    const double t = f - static_cast<double>(i);
    std::array<int, 3> rgb{};
    for (std::size_t k = 0; k < 3; ++k) rgb[k] = static_cast<int>(std::lround(stops[i][k] + t * (stops[i + 1][k] - stops[i][k])));
    std::array<char, 8> hex{};
    std::snprintf(hex.data(), hex.size(), "#%02x%02x%02x", rgb[0], rgb[1], rgb[2]);
    return hex.data();
}

}  // namespace libfloor
