// SPDX-License-Identifier: GPL-3.0-or-later
#include <libfloor/wifi/heatmap_svg.hpp>

#include <libfloor/io/number_format.hpp>
#include <libfloor/io/svg_document.hpp>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cmath>
#include <functional>
#include <optional>

namespace libfloor {
namespace {

// Coordinates to 0.01 px; the legend's figures with `decimals` digits.
std::string num(double v, int decimals = 2) { return formatNumber(v, decimals); }

// Blue (weak) → cyan → green → yellow → red (strong), by linear blends between five stops.
std::string colour(double fraction) {
    constexpr std::array<std::array<double, 3>, 5> stops{{{0, 0, 160}, {0, 190, 230}, {30, 190, 60}, {250, 220, 0}, {220, 30, 20}}};
    const double f = std::clamp(std::isfinite(fraction) ? fraction : 0.0, 0.0, 1.0) * 4.0;
    const auto i = std::min(static_cast<std::size_t>(f), std::size_t{3});
    const double t = f - static_cast<double>(i);
    std::array<char, 8> hex{};
    std::array<int, 3> rgb{};
    for (std::size_t k = 0; k < 3; ++k) rgb[k] = static_cast<int>(std::lround(stops[i][k] + t * (stops[i + 1][k] - stops[i][k])));
    std::snprintf(hex.data(), hex.size(), "#%02x%02x%02x", rgb[0], rgb[1], rgb[2]);
    return hex.data();
}

struct Canvas {
    double minX = 0.0;
    double maxY = 0.0;
    double scale = 1.0;
    double margin = 20.0;
    double offsetX = 0.0;  // panel offset in pixels
    double px(double x) const { return offsetX + margin + (x - minX) * scale; }
    double py(double y) const { return margin + 30.0 + (maxY - y) * scale; }
};

// One panel: coloured cells, walls, legend. `value` gives a cell's value (nullopt: no colour).
void drawPanel(SvgDocument& svg, const Building& building, const WifiEnvironment& environment, std::size_t floor,
               const HeatmapOptions& options, const Canvas& canvas, const std::string& title, double low, double high,
               const std::string& unit, const std::function<std::optional<double>(Vec3)>& value) {
    const Box3& box = environment.bounds();
    const double cell = options.cellSize > 0 ? options.cellSize : 1.0;
    const int columns = std::max(1, static_cast<int>(std::ceil((box.max.x - box.min.x) / cell)));
    const int rows = std::max(1, static_cast<int>(std::ceil((box.max.y - box.min.y) / cell)));
    svg.textElement("text", {{"x", num(canvas.px(box.min.x))}, {"y", num(canvas.margin + 14.0)}, {"font-family", "sans-serif"},
                             {"font-size", "14"}},
                    title);
    svg.beginGroup({{"shape-rendering", "crispEdges"}});
    const double z = environment.floorElevation(floor) + options.phoneHeight;
    for (int r = 0; r < rows; ++r) {
        for (int c = 0; c < columns; ++c) {
            const double x0 = box.min.x + c * cell;
            const double y0 = box.min.y + r * cell;
            const Vec2 centre{x0 + cell / 2, y0 + cell / 2};
            if (!environment.floorArea(floor).contains(centre)) continue;
            const auto v = value({centre.x, centre.y, z});
            if (!v) continue;
            svg.element("rect", {{"x", num(canvas.px(x0))}, {"y", num(canvas.py(y0 + cell))}, {"width", num(cell * canvas.scale)},
                                 {"height", num(cell * canvas.scale)}, {"fill", colour((*v - low) / (high - low))}});
        }
    }
    svg.endGroup();
    svg.beginGroup({{"stroke", "#202020"}, {"stroke-linecap", "square"}});
    for (const Wall& wall : building.floors[floor].walls) {
        const double width = std::max(wall.thickness * canvas.scale, 1.0);
        SvgAttributes line{{"x1", num(canvas.px(wall.start.x))}, {"y1", num(canvas.py(wall.start.y))},
                           {"x2", num(canvas.px(wall.end.x))},   {"y2", num(canvas.py(wall.end.y))},
                           {"stroke-width", num(width)}};
        if (wall.material == WallMaterial::Glass) line.emplace_back("stroke", "#5090d0");
        svg.element("line", line);
    }
    svg.endGroup();
    // Legend: ten steps below the map.
    const double legendY = canvas.py(box.min.y) + 12.0;
    const double step = std::min(30.0, (box.max.x - box.min.x) * canvas.scale / 10.0);
    for (int i = 0; i < 10; ++i) {
        svg.element("rect", {{"x", num(canvas.px(box.min.x) + i * step)}, {"y", num(legendY)}, {"width", num(step)}, {"height", "12"},
                             {"fill", colour((i + 0.5) / 10.0)}});
    }
    svg.textElement("text", {{"x", num(canvas.px(box.min.x))}, {"y", num(legendY + 26.0)}, {"font-family", "sans-serif"},
                             {"font-size", "11"}},
                    num(low, 0) + " " + unit);
    svg.textElement("text", {{"x", num(canvas.px(box.min.x) + 10 * step)}, {"y", num(legendY + 26.0)}, {"font-family", "sans-serif"},
                             {"font-size", "11"}, {"text-anchor", "end"}},
                    num(high, 0) + " " + unit);
}

Canvas makeCanvas(const WifiEnvironment& environment, const HeatmapOptions& options) {
    Canvas canvas;
    canvas.minX = environment.bounds().min.x;
    canvas.maxY = environment.bounds().max.y;
    canvas.scale = options.pixelsPerMetre > 0 ? options.pixelsPerMetre : 6.0;
    return canvas;
}

double panelWidth(const WifiEnvironment& environment, const Canvas& canvas) {
    return (environment.bounds().max.x - environment.bounds().min.x) * canvas.scale + 2 * canvas.margin;
}

double panelHeight(const WifiEnvironment& environment, const Canvas& canvas) {
    return (environment.bounds().max.y - environment.bounds().min.y) * canvas.scale + 2 * canvas.margin + 70.0;
}

// A white picture of width × height px.
SvgDocument picture(double width, double height) {
    const std::string w = num(width, 0), h = num(height, 0);
    SvgDocument svg({{"width", w}, {"height", h}, {"viewBox", "0 0 " + w + " " + h}}, {.layout = SvgLayout::Flat});
    svg.element("rect", {{"width", "100%"}, {"height", "100%"}, {"fill", "#ffffff"}});
    return svg;
}

}  // namespace

std::string heatmapSvg(const Building& building, const WifiEnvironment& environment, const AccessPointModel& model,
                       std::size_t floor, const HeatmapOptions& options) {
    const Canvas canvas = makeCanvas(environment, options);
    const std::string title = "Access point " + model.accessPointId + " (" + std::string(toString(model.kind)) +
                              "), floor " + environment.floorId(floor) + ": predicted RSSI";
    // Wide enough for the title on a small floor (about 8 px per character at 14 px).
    const double width = std::max(panelWidth(environment, canvas), 8.0 * static_cast<double>(title.size()) + 2 * canvas.margin);
    SvgDocument svg = picture(width, panelHeight(environment, canvas));
    drawPanel(svg, building, environment, floor, options, canvas, title, options.minRssi, options.maxRssi, "dBm",
              [&](Vec3 p) { return predictRssi(environment, model, floor, p); });
    if (const PropagationParams* params = model.paramsFor(floor)) {
        svg.element("circle", {{"cx", num(canvas.px(params->position.x))}, {"cy", num(canvas.py(params->position.y))}, {"r", "5"},
                               {"fill", "none"}, {"stroke", "#000000"}, {"stroke-width", "2"}});
    }
    return svg.finish();
}

std::string coverageSvg(const Building& building, const WifiEnvironment& environment,
                        const std::vector<AccessPointModel>& models, std::size_t floor, const HeatmapOptions& options) {
    Canvas canvas = makeCanvas(environment, options);
    const double width = panelWidth(environment, canvas);
    SvgDocument svg = picture(2 * width, panelHeight(environment, canvas));
    auto strongest = [&](Vec3 p) -> std::optional<double> {
        std::optional<double> best;
        for (const AccessPointModel& m : models) {
            const auto v = predictRssi(environment, m, floor, p);
            if (v && (!best || *v > *best)) best = v;
        }
        return best;
    };
    drawPanel(svg, building, environment, floor, options, canvas, "Floor " + environment.floorId(floor) + ": strongest signal",
              options.minRssi, options.maxRssi, "dBm", strongest);
    canvas.offsetX = width;
    const double countScale = std::max(1.0, std::min(static_cast<double>(models.size()), 10.0));
    drawPanel(svg, building, environment, floor, options, canvas,
              "Access points above " + num(options.coverageThreshold, 0) + " dBm", 0.0, countScale, "APs",
              [&](Vec3 p) -> std::optional<double> {
                  int count = 0;
                  for (const AccessPointModel& m : models) {
                      const auto v = predictRssi(environment, m, floor, p);
                      if (v && *v >= options.coverageThreshold) ++count;
                  }
                  return static_cast<double>(count);
              });
    return svg.finish();
}

}  // namespace libfloor
