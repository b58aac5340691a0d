// SPDX-License-Identifier: GPL-3.0-or-later
#include <libfloor/plan/accuracy_svg.hpp>

#include <libfloor/io/number_format.hpp>
#include <libfloor/io/svg_document.hpp>

#include "plan_picture.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>

namespace libfloor {

namespace {

// Coordinates to 0.1 px; the figures with `decimals` digits.
std::string num(double v, int decimals = 1) { return formatNumber(v, decimals); }

// Green (accurate) → yellow → orange → red (poor), linear blends between four stops.
std::string colour(double fraction) {
    constexpr std::array<std::array<double, 3>, 4> stops{{{26, 150, 65}, {166, 217, 106}, {253, 174, 97}, {215, 25, 28}}};
    return blendedColour(stops, std::clamp(std::isfinite(fraction) ? fraction : 1.0, 0.0, 1.0));
}

}  // namespace

std::string accuracySvg(const rt::MapBundle& bundle, const AccuracyModel& model, const AccuracyMap& map,
                        std::uint16_t floor, const std::vector<PlannedDevice>& proposed, const AccuracySvgOptions& options) {
    if (floor >= model.floorIds.size()) return {};
    const PlanPictureFrame frame = planPictureFrame(bundle, model, floor, options.pixelsPerMetre);
    const double margin = PlanPictureFrame::kMarginPx;
    const double width = frame.width, height = frame.height;
    auto px = [&](double x) { return num(frame.x(x)); };
    auto py = [&](double y) { return num(frame.y(y)); };

    const FloorAccuracy& figures = map.floors[floor];
    const std::string widthText = num(width, 0), heightText = num(height, 0);
    SvgDocument svg({{"width", widthText}, {"height", heightText}, {"viewBox", "0 0 " + widthText + " " + heightText}}, {.xmlDeclaration = false, .layout = SvgLayout::Flat});
    svg.element("rect", {{"width", "100%"}, {"height", "100%"}, {"fill", "#ffffff"}});
    svg.textElement("text", {{"x", num(margin)}, {"y", "18"}, {"font-family", "sans-serif"}, {"font-size", "13"}},
                    "Expected accuracy, floor " + model.floorIds[floor] + " (Cramér–Rao bound, RMS horizontal error)");
    svg.textElement("text", {{"x", num(margin)}, {"y", "36"}, {"font-family", "sans-serif"}, {"font-size", "11"}},
                    "median " + num(figures.medianM, 2) + " m, p90 " + num(figures.p90M, 2) + " m, " +
                        num(100.0 * figures.shareUnderTarget, 1) + " % of " + num(figures.areaM2, 0) + " m² within " +
                        num(map.targetM, 1) + " m");
    drawFloorTrianglesAndWalls(svg, bundle, model, floor, frame, [&](std::size_t t) { return colour(map.boundM[t] / options.scaleMaxM); });
    svg.beginGroup({{"fill", "#1f3bb3"}, {"stroke", "#ffffff"}, {"stroke-width", "1"}});
    for (const rt::BundleAccessPoint& ap : bundle.accessPoints())
        if (ap.hasPosition && ap.floor == floor) svg.element("circle", {{"cx", px(ap.x)}, {"cy", py(ap.y)}, {"r", "4"}});
    for (const rt::BundleBeacon& b : bundle.beacons())
        if (b.floor == floor)
            svg.element("rect", {{"x", num(frame.x(b.x) - 3.5)}, {"y", num(frame.y(b.y) - 3.5)},
                                 {"width", "7"}, {"height", "7"}});
    svg.endGroup();
    svg.beginGroup({{"fill", "#d400d4"}, {"stroke", "#ffffff"}, {"stroke-width", "1"}, {"font-family", "sans-serif"}, {"font-size", "10"}});
    for (const PlannedDevice& d : proposed) {
        if (d.floor != floor) continue;
        if (d.beacon)
            svg.element("rect", {{"x", num(frame.x(d.position.x) - 5)},
                                 {"y", num(frame.y(d.position.y) - 5)}, {"width", "10"}, {"height", "10"}});
        else
            svg.element("circle", {{"cx", px(d.position.x)}, {"cy", py(d.position.y)}, {"r", "6"}});
        svg.textElement("text", {{"x", num(frame.x(d.position.x) + 8)},
                                 {"y", num(frame.y(d.position.y) - 6)}, {"stroke", "none"}},
                        d.id);
    }
    svg.endGroup();
    // Legend: a bar of ten steps with ticks in metres.
    const double legendTop = height - PlanPictureFrame::kLegendPx + 10.0;
    const double barWidth = 300.0;
    const int steps = 20;
    for (int i = 0; i < steps; ++i)
        svg.element("rect", {{"x", num(margin + barWidth * i / steps)}, {"y", num(legendTop)}, {"width", num(barWidth / steps + 0.5)},
                             {"height", "12"}, {"fill", colour((i + 0.5) / steps)}});
    for (int i = 0; i <= 4; ++i) {
        const double value = options.scaleMaxM * i / 4.0;
        svg.textElement("text", {{"x", num(margin + barWidth * i / 4.0)}, {"y", num(legendTop + 26)}, {"font-family", "sans-serif"},
                                 {"font-size", "10"}, {"text-anchor", "middle"}},
                        (i == 4 ? "≥ " : "") + num(value, 1) + " m");
    }
    svg.textElement("text", {{"x", num(margin)}, {"y", num(legendTop + 44)}, {"font-family", "sans-serif"}, {"font-size", "10"}},
                    "circles: access points, squares: beacons, magenta: proposed");
    return svg.finish();
}

}  // namespace libfloor
