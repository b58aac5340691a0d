// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/plots/track_plot.hpp>

#include <libfloor_rt/number_format.hpp>
#include <libfloor_rt/plots/svg_document.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

namespace libfloor::rt {

namespace {

constexpr double kPanelWidth = 900.0;
constexpr double kMargin = 30.0;
constexpr double kChartHeight = 220.0;

// Coordinates and figures to 0.01: the same bytes on every platform.
std::string number(double v) { return formatNumber(v, 2); }

struct Frame {
    double minX = 0, minY = 0, scale = 1, top = 0, height = 0;
    double px(double x) const { return kMargin + (x - minX) * scale; }
    double py(double y) const { return top + height - (y - minY) * scale; }  // plan y up, SVG y down
};

void extend(double x, double y, double& minX, double& minY, double& maxX, double& maxY) {
    if (!std::isfinite(x) || !std::isfinite(y)) return;
    minX = std::min(minX, x);
    minY = std::min(minY, y);
    maxX = std::max(maxX, x);
    maxY = std::max(maxY, y);
}

void polyline(SvgDocument& svg, const std::vector<std::pair<double, double>>& points, const Frame& f, SvgAttributes style) {
    if (points.size() < 2) return;
    std::string text;
    for (const auto& [x, y] : points) text += number(f.px(x)) + "," + number(f.py(y)) + " ";
    style.insert(style.begin(), {"fill", "none"});
    style.emplace_back("points", std::move(text));
    svg.element("polyline", style);
}

// The truth path and the estimated path.
const SvgAttributes kTruthStyle{{"stroke", "#1a9a3a"}, {"stroke-width", "2.5"}};
const SvgAttributes kEstimateStyle{{"stroke", "#2050d0"}, {"stroke-width", "1.5"}, {"stroke-opacity", "0.8"}};

}  // namespace

std::string trackPlotSvg(const TrackPlotInput& in) {
    std::set<int> floors;
    for (const TrackPoint& p : in.track) floors.insert(p.floor);
    for (const TruthPoint& t : in.truth)
        if (t.floor) floors.insert(*t.floor);
    if (floors.empty()) floors.insert(0);

    // One scale for every panel: the extent of the plan and both paths.
    double minX = std::numeric_limits<double>::max(), minY = minX, maxX = -minX, maxY = -minX;
    if (in.display) {
        for (const DisplayWall& w : in.display->walls) {
            extend(w.x0, w.y0, minX, minY, maxX, maxY);
            extend(w.x1, w.y1, minX, minY, maxX, maxY);
        }
        for (const DisplayPolygon& p : in.display->polygons)
            for (const auto& [x, y] : p.points) extend(x, y, minX, minY, maxX, maxY);
    }
    for (const TrackPoint& p : in.track) extend(p.x, p.y, minX, minY, maxX, maxY);
    for (const TruthPoint& t : in.truth) extend(t.x, t.y, minX, minY, maxX, maxY);
    if (!(maxX > minX)) maxX = minX + 1.0;
    if (!(maxY > minY)) maxY = minY + 1.0;
    const double scale = (kPanelWidth - 2 * kMargin) / (maxX - minX);
    const double panelHeight = (maxY - minY) * scale;
    const bool chart = in.evaluation && !in.evaluation->points.empty();
    const double totalHeight = 40.0 + static_cast<double>(floors.size()) * (panelHeight + 50.0) + (chart ? kChartHeight + 60.0 : 0.0);

    SvgDocument svg({{"width", number(kPanelWidth)}, {"height", number(totalHeight)}, {"font-family", "sans-serif"}, {"font-size", "13"}},
                    {.xmlDeclaration = false, .layout = SvgLayout::Flat});
    svg.element("rect", {{"width", "100%"}, {"height", "100%"}, {"fill", "white"}});
    svg.textElement("text", {{"x", number(kMargin)}, {"y", "24"}, {"font-size", "16"}}, in.title);
    double top = 40.0;
    for (const int floor : floors) {
        Frame f{minX, minY, scale, top + 20.0, panelHeight};
        const std::string name = floor >= 0 && static_cast<std::size_t>(floor) < in.floorNames.size() ? in.floorNames[floor]
                                                                                                    : std::to_string(floor);
        svg.textElement("text", {{"x", number(kMargin)}, {"y", number(top + 14.0)}},
                        "floor " + name + " — green: truth, blue: estimate, orange rings: estimate flagged lost");
        if (in.display) {
            for (const DisplayPolygon& p : in.display->polygons) {
                if (p.floor != floor || p.points.size() < 3) continue;
                const char* fill = p.role == 1 ? "#ffffff" : p.role == 2 ? "#eef7ee" : p.role == 3 ? "#e6e0f0" : p.role == 4 ? "#f0e0e0" : "#f3f3f3";
                std::string points;
                for (const auto& [x, y] : p.points) points += number(f.px(x)) + "," + number(f.py(y)) + " ";
                svg.element("polygon", {{"fill", fill}, {"stroke", "#cccccc"}, {"stroke-width", "0.5"}, {"points", points}});
            }
            for (const DisplayWall& w : in.display->walls) {
                if (w.floor != floor) continue;
                svg.element("line", {{"x1", number(f.px(w.x0))}, {"y1", number(f.py(w.y0))}, {"x2", number(f.px(w.x1))},
                                     {"y2", number(f.py(w.y1))}, {"stroke", "#444444"},
                                     {"stroke-width", number(std::max(1.0, static_cast<double>(w.thickness) * scale))}});
            }
            for (const DisplayOpening& o : in.display->openings) {
                if (o.floor != floor) continue;
                svg.element("line", {{"x1", number(f.px(o.x0))}, {"y1", number(f.py(o.y0))}, {"x2", number(f.px(o.x1))},
                                     {"y2", number(f.py(o.y1))}, {"stroke", o.isDoor ? "#ffffff" : "#99ccff"}, {"stroke-width", "3"}});
            }
        }
        // Paths, broken where they leave this floor.
        std::vector<std::pair<double, double>> run;
        for (const TruthPoint& t : in.truth) {
            if (t.floor && *t.floor == floor) {
                run.emplace_back(t.x, t.y);
            } else {
                polyline(svg, run, f, kTruthStyle);
                run.clear();
            }
        }
        polyline(svg, run, f, kTruthStyle);
        run.clear();
        for (const TrackPoint& p : in.track) {
            if (p.floor == floor) {
                run.emplace_back(p.x, p.y);
            } else {
                polyline(svg, run, f, kEstimateStyle);
                run.clear();
            }
        }
        polyline(svg, run, f, kEstimateStyle);
        for (const TrackPoint& p : in.track)
            if (p.lost && p.floor == floor)
                svg.element("circle", {{"cx", number(f.px(p.x))}, {"cy", number(f.py(p.y))}, {"r", "4"}, {"fill", "none"},
                                       {"stroke", "#e07000"}, {"stroke-width", "1.5"}});
        top += panelHeight + 50.0;
    }

    if (chart) {
        const TrackEvaluation& ev = *in.evaluation;
        const double t0 = static_cast<double>(ev.points.front().tMs), t1 = static_cast<double>(ev.points.back().tMs);
        const double span = std::max(1.0, t1 - t0);
        const double maxError = std::max(1.0, std::ceil(ev.maxM));
        const double left = kMargin + 30.0, width = kPanelWidth - left - kMargin, chartTop = top + 20.0;
        const auto cx = [&](std::int64_t t) { return left + (static_cast<double>(t) - t0) / span * width; };
        const auto cy = [&](double e) { return chartTop + kChartHeight - e / maxError * kChartHeight; };
        svg.textElement("text", {{"x", number(kMargin)}, {"y", number(top + 10.0)}},
                        "error over time (m); median " + number(ev.medianM) + ", p75 " + number(ev.p75M) + ", p90 " + number(ev.p90M) +
                            "; red ticks: wrong floor, grey: lost");
        svg.element("rect", {{"x", number(left)}, {"y", number(chartTop)}, {"width", number(width)}, {"height", number(kChartHeight)},
                             {"fill", "none"}, {"stroke", "#888888"}});
        for (int k = 0; k <= 4; ++k) {
            const double e = maxError * k / 4.0;
            svg.textElement("text", {{"x", number(kMargin)}, {"y", number(cy(e) + 4.0)}, {"font-size", "10"}}, number(e));
        }
        for (const PointError& p : ev.points) {
            if (p.lost)
                svg.element("line", {{"x1", number(cx(p.tMs))}, {"y1", number(chartTop)}, {"x2", number(cx(p.tMs))},
                                     {"y2", number(chartTop + kChartHeight)}, {"stroke", "#dddddd"}});
            if (p.floorKnown && !p.floorHit)
                svg.element("line", {{"x1", number(cx(p.tMs))}, {"y1", number(chartTop + kChartHeight)}, {"x2", number(cx(p.tMs))},
                                     {"y2", number(chartTop + kChartHeight + 8.0)}, {"stroke", "#d02020"}});
        }
        std::string points;
        for (const PointError& p : ev.points) points += number(cx(p.tMs)) + "," + number(cy(p.errorM)) + " ";
        svg.element("polyline", {{"fill", "none"}, {"stroke", "#2050d0"}, {"stroke-width", "1.5"}, {"points", points}});
        svg.textElement("text", {{"x", number(left)}, {"y", number(chartTop + kChartHeight + 22.0)}, {"font-size", "10"}},
                        number(0.0) + " s");
        svg.textElement("text", {{"x", number(left + width - 40.0)}, {"y", number(chartTop + kChartHeight + 22.0)}, {"font-size", "10"}},
                        number(span / 1000.0) + " s");
    }
    return svg.finish();
}

}  // namespace libfloor::rt
