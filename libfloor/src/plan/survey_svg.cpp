// SPDX-License-Identifier: GPL-3.0-or-later
#include <libfloor/plan/survey_svg.hpp>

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

std::string num(double v, int decimals = 1) { return formatNumber(v, decimals); }

// White (nothing to gain) → yellow → orange → dark red (most to gain), linear blends.
std::string colour(double fraction) {
    constexpr std::array<std::array<double, 3>, 4> stops{{{255, 255, 255}, {254, 224, 139}, {244, 109, 67}, {165, 0, 38}}};
    return blendedColour(stops, std::clamp(std::isfinite(fraction) ? fraction : 0.0, 0.0, 1.0));
}

}  // namespace

std::string surveySvg(const rt::MapBundle& bundle, const AccuracyModel& model, const SurveyPlan& plan, std::uint16_t floor,
                      const SurveySvgOptions& options) {
    if (floor >= model.floorIds.size() || floor >= plan.floors.size()) return {};
    const PlanPictureFrame frame = planPictureFrame(bundle, model, floor, options.pixelsPerMetre);
    const double margin = PlanPictureFrame::kMarginPx;
    const double width = frame.width, height = frame.height;
    auto sx = [&](double x) { return frame.x(x); };
    auto sy = [&](double y) { return frame.y(y); };
    auto px = [&](double x) { return num(sx(x)); };
    auto py = [&](double y) { return num(sy(y)); };

    double top = 0.0;
    for (std::uint32_t s = model.floorSampleStart[floor]; s < model.floorSampleStart[floor + 1]; ++s)
        top = std::max(top, plan.sampleValue[s]);
    const SurveyFloorFigures& figures = plan.floors[floor];
    const SurveyRoute& route = plan.route;
    const double routeLength = floor < route.floorLengthM.size() ? route.floorLengthM[floor] : 0.0;
    std::size_t chosen = 0;
    for (const SurveyPlace& p : plan.places) chosen += p.floor == floor ? 1 : 0;
    std::string wholeRoute = "blue: the route";
    if (route.floors.size() > 1) {
        wholeRoute += ", " + num(route.lengthM, 1) + " m through floors";
        for (std::size_t k = 0; k < route.floors.size(); ++k) wholeRoute += (k ? " → " : " ") + model.floorIds[route.floors[k]];
        wholeRoute += "; orange: where it changes floor";
    }

    const std::string widthText = num(width, 0), heightText = num(height, 0);
    SvgDocument svg({{"width", widthText}, {"height", heightText}, {"viewBox", "0 0 " + widthText + " " + heightText}},
                    {.xmlDeclaration = false, .layout = SvgLayout::Flat});
    svg.element("rect", {{"width", "100%"}, {"height", "100%"}, {"fill", "#ffffff"}});
    svg.textElement("text", {{"x", num(margin)}, {"y", "18"}, {"font-family", "sans-serif"}, {"font-size", "13"}},
                    "Survey plan, floor " + model.floorIds[floor] + " (radio-map variance one reference would remove)");
    svg.textElement("text", {{"x", num(margin)}, {"y", "36"}, {"font-family", "sans-serif"}, {"font-size", "11"}},
                    "variance summed over access points: " + num(figures.varianceBeforeDb2, 3) + " dB² now, " +
                        num(figures.varianceAfterDb2, 3) + " after " + std::to_string(chosen) + " places; route " +
                        num(routeLength, 1) + " m");
    drawFloorTrianglesAndWalls(svg, bundle, model, floor, frame, [&](std::size_t t) { return colour(top > 0.0 ? plan.sampleValue[model.sampleOf[t]] / top : 0.0); });
    svg.beginGroup({{"fill", "#707070"}});
    for (const SurveyPrior::Place& p : plan.prior.places)
        if (p.floor == floor) svg.element("circle", {{"cx", px(p.position.x)}, {"cy", py(p.position.y)}, {"r", "1.5"}});
    svg.endGroup();
    svg.beginGroup({{"fill", "none"}, {"stroke", "#1f3bb3"}, {"stroke-width", "2.5"}, {"stroke-linejoin", "round"}});
    // Every leg's stretches on this floor (a stair's own points carry its lower floor: it shows
    // there; an elevator ride is drawn as its floor-change markers only), as polylines.
    for (const SurveyLeg& leg : route.legs) {
        std::string points;
        std::size_t count = 0;
        const auto flush = [&] {
            if (count >= 2) svg.element("polyline", {{"points", points}});
            points.clear();
            count = 0;
        };
        for (std::size_t k = 0; k + 1 < leg.points.size(); ++k) {
            const rt::RoutePoint &a = leg.points[k], &b = leg.points[k + 1];
            if (a.move == rt::RouteMove::Elevator || (a.floor != floor && b.floor != floor)) {
                flush();
                continue;
            }
            if (count == 0) {
                points = px(a.x) + "," + py(a.y);
                count = 1;
            }
            points += " " + px(b.x) + "," + py(b.y);
            ++count;
        }
        flush();
    }
    svg.endGroup();
    // Where the route changes floor: an orange diamond where it leaves this floor ("↑ L1" or
    // "↓ L0" and the element) and where it arrives from another.
    svg.beginGroup({{"fill", "#ff7f0e"}, {"stroke", "#ffffff"}, {"stroke-width", "1"}, {"font-family", "sans-serif"}, {"font-size", "10"}});
    const auto diamond = [&](Vec2 at, const std::string& label) {
        const double x = sx(at.x), y = sy(at.y);
        svg.element("polygon", {{"class", "floor-change"},
                                {"points", num(x) + "," + num(y - 7) + " " + num(x + 7) + "," + num(y) + " " + num(x) + "," +
                                               num(y + 7) + " " + num(x - 7) + "," + num(y)}});
        svg.textElement("text", {{"x", num(x + 9)}, {"y", num(y + 4)}, {"stroke", "#ffffff"}, {"stroke-width", "3"},
                                 {"paint-order", "stroke"}, {"fill", "#8a3f00"}},
                        label);
    };
    for (const SurveyFloorChange& c : route.floorChanges) {
        const bool up = model.floorElevation[c.toFloor] > model.floorElevation[c.fromFloor];
        const std::string how = std::string(rt::toString(c.move)) + (c.via.empty() ? "" : " " + c.via);
        if (c.fromFloor == floor) diamond(c.from, std::string(up ? "↑ " : "↓ ") + model.floorIds[c.toFloor] + " (" + how + ")");
        if (c.toFloor == floor) diamond(c.to, "from " + model.floorIds[c.fromFloor] + " (" + how + ")");
    }
    svg.endGroup();
    svg.beginGroup({{"fill", "#d400d4"}, {"stroke", "#ffffff"}, {"stroke-width", "1"}, {"font-family", "sans-serif"}, {"font-size", "10"}});
    for (std::size_t i = 0; i < plan.places.size(); ++i) {
        const SurveyPlace& p = plan.places[i];
        if (p.floor != floor) continue;
        svg.element("circle", {{"cx", px(p.position.x)}, {"cy", py(p.position.y)}, {"r", "5"}});
        svg.textElement("text", {{"x", num(sx(p.position.x) + 7)}, {"y", num(sy(p.position.y) - 6)}, {"stroke", "none"}},
                        std::to_string(i + 1));
    }
    svg.endGroup();
    // Legend: a bar of twenty steps with ticks in dB².
    const double legendTop = height - PlanPictureFrame::kLegendPx + 10.0;
    const double barWidth = 300.0;
    const int steps = 20;
    for (int i = 0; i < steps; ++i)
        svg.element("rect", {{"x", num(margin + barWidth * i / steps)}, {"y", num(legendTop)}, {"width", num(barWidth / steps + 0.5)},
                             {"height", "12"}, {"fill", colour((i + 0.5) / steps)}, {"stroke", "#c0c0c0"}, {"stroke-width", "0.3"}});
    for (int i = 0; i <= 4; ++i)
        svg.textElement("text", {{"x", num(margin + barWidth * i / 4.0)}, {"y", num(legendTop + 26)}, {"font-family", "sans-serif"},
                                 {"font-size", "10"}, {"text-anchor", i == 0 ? "start" : "middle"}},
                        num(top * i / 4.0, 3) + " dB²");
    svg.textElement("text", {{"x", num(margin)}, {"y", num(legendTop + 44)}, {"font-family", "sans-serif"}, {"font-size", "10"}},
                    "grey: survey places so far, magenta: places to measure (in the order chosen)");
    svg.textElement("text", {{"x", num(margin)}, {"y", num(legendTop + 58)}, {"font-family", "sans-serif"}, {"font-size", "10"}},
                    wholeRoute);
    return svg.finish();
}

}  // namespace libfloor
