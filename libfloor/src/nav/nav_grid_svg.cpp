// SPDX-License-Identifier: GPL-3.0-or-later
#include <libfloor/nav/nav_grid_svg.hpp>

#include <libfloor/io/number_format.hpp>

#include "nav/nav_svg_legend.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <map>

namespace libfloor {
namespace {

const char* classColour(rt::NavSurfaceClass c) {
    switch (c) {
        case rt::NavSurfaceClass::Floor: return "#3b6fc4";
        case rt::NavSurfaceClass::Stair: return "#ee8a1a";
        case rt::NavSurfaceClass::Landing: return "#c9a227";
        case rt::NavSurfaceClass::Door: return "#e0218a";
        case rt::NavSurfaceClass::Outdoor: return "#2f9e50";
        case rt::NavSurfaceClass::Elevator: return "#8e44ad";
        case rt::NavSurfaceClass::Escalator: return "#c0392b";
        case rt::NavSurfaceClass::Ramp: return "#16a085";
    }
    return "#000000";
}

bool isStairLike(rt::NavSurfaceClass c) {
    return c == rt::NavSurfaceClass::Stair || c == rt::NavSurfaceClass::Landing || c == rt::NavSurfaceClass::Ramp ||
           c == rt::NavSurfaceClass::Escalator;
}

std::string importanceColour(double iota) {
    const double t = std::clamp(iota, 0.0, 1.0);
    const int red = static_cast<int>(std::lround(140 + 115 * t));
    const int green = static_cast<int>(std::lround(20 + 215 * t));
    const int blue = static_cast<int>(std::lround(20 + 120 * t * t));
    char text[8];
    std::snprintf(text, sizeof text, "#%02x%02x%02x", red, green, blue);
    return text;
}

// Grid coordinates to 0.001 px.
std::string number(double value) { return formatNumber(value, 3); }

}  // namespace

std::string renderNavGridSvg(const NavGrid& grid, const std::string& floorId, const NavGridSvgOptions& options) {
    const auto found = std::find(grid.floorIds.begin(), grid.floorIds.end(), floorId);
    const rt::NavGridView view = grid.view();
    std::vector<std::uint32_t> shown;
    if (found != grid.floorIds.end()) {
        const auto floor = static_cast<std::uint8_t>(found - grid.floorIds.begin());
        for (std::uint32_t v = 0; v < grid.vertices.size(); ++v)
            if (grid.vertices[v].floorIndex == floor && (grid.vertices[v].flags & rt::kNavShaft) == 0) shown.push_back(v);
    }
    // Frame: the floor's vertices plus one spacing of margin; y grows upwards in the building.
    double minX = 0, minY = 0, maxX = 1, maxY = 1;
    if (!shown.empty()) {
        minX = minY = 1e300;
        maxX = maxY = -1e300;
        for (std::uint32_t v : shown) {
            const rt::NavPoint p = view.position(v);
            minX = std::min(minX, p.x);
            maxX = std::max(maxX, p.x);
            minY = std::min(minY, p.y);
            maxY = std::max(maxY, p.y);
        }
    }
    const double gs = grid.header.spacingCm > 0 ? view.spacing() : 0.25;
    minX -= gs;
    minY -= gs;
    maxX += gs;
    maxY += gs;
    const double scale = options.pixelsPerMetre;
    auto sx = [&](double x) { return number((x - minX) * scale); };
    auto sy = [&](double y) { return number((maxY - y) * scale); };
    const double width = (maxX - minX) * scale, planHeight = (maxY - minY) * scale;
    auto root = [&](double height) -> SvgAttributes {
        return {{"width", number(width)}, {"height", number(height)}, {"viewBox", "0 0 " + number(width) + " " + number(height)}};
    };
    SvgDocument svg(root(planHeight), {.layout = SvgLayout::Flat});
    svg.element("rect", {{"width", "100%"}, {"height", "100%"}, {"fill", "#ffffff"}});
    if (found == grid.floorIds.end()) {
        svg.textElement("text", {{"x", "4"}, {"y", "16"}, {"font-size", "12"}}, "no floor '" + floorId + "' in this navigation grid");
        return svg.finish();
    }
    const auto floorIndex = static_cast<std::uint8_t>(found - grid.floorIds.begin());
    auto elementOf = [&](std::uint32_t v) -> const std::string& {
        static const std::string none;
        const std::uint32_t region = v < grid.sourceRegion.size() ? grid.sourceRegion[v] : UINT32_MAX;
        return region < grid.sourceElements.size() ? grid.sourceElements[region] : none;
    };
    if (options.surface) {
        svg.beginGroup({{"fill", "#e8e8e8"}, {"stroke", "#b0b0b0"}, {"stroke-width", "0.5"}, {"fill-rule", "evenodd"}});
        for (const SurfaceRegion& region : options.surface->regions) {
            if (region.floorId != floorId) continue;
            std::string path;
            auto ring = [&](const std::vector<Vec2>& points) {
                for (std::size_t k = 0; k < points.size(); ++k)
                    path += (k == 0 ? "M" : "L") + sx(points[k].x) + " " + sy(points[k].y);
                if (!points.empty()) path += "Z";
            };
            ring(region.area.outer);
            for (const auto& hole : region.area.holes) ring(hole);
            svg.element("path", {{"d", path}});
        }
        svg.endGroup();
    }
    if (options.drawEdges && !shown.empty()) {
        svg.beginGroup({{"stroke", "#9a9a9a"}, {"stroke-width", number(std::max(0.5, 0.012 * scale))}});
        const auto floor = grid.vertices[shown.front()].floorIndex;
        for (std::uint32_t v : shown)
            for (std::uint32_t u : view.neighboursOf(v)) {
                if (u < v || grid.vertices[u].floorIndex != floor || (grid.vertices[u].flags & rt::kNavShaft) != 0) continue;
                const rt::NavPoint p = view.position(v), q = view.position(u);
                svg.element("line", {{"x1", sx(p.x)}, {"y1", sy(p.y)}, {"x2", sx(q.x)}, {"y2", sy(q.y)}});
            }
        svg.endGroup();
    }
    const std::string radius = number(gs * 0.2 * scale);
    // Stair vertices of the floor below that reach this one, faint, to show where they join.
    std::map<std::string, bool> arriving;
    for (std::uint32_t v : shown)
        for (std::uint32_t u : view.neighboursOf(v))
            if (grid.vertices[u].floorIndex != floorIndex && isStairLike(view.surfaceClass(u))) arriving[elementOf(u)] = true;
    if (!arriving.empty()) {
        svg.beginGroup({{"stroke", "none"}, {"fill-opacity", "0.35"}});
        for (std::uint32_t u = 0; u < grid.vertices.size(); ++u) {
            if (grid.vertices[u].floorIndex == floorIndex || !isStairLike(view.surfaceClass(u)) || !arriving.count(elementOf(u)))
                continue;
            const rt::NavPoint p = view.position(u);
            svg.element("circle", {{"cx", sx(p.x)}, {"cy", sy(p.y)}, {"r", radius}, {"fill", classColour(view.surfaceClass(u))}});
        }
        svg.endGroup();
    }
    std::array<bool, 256> present{};
    bool estimated = false;
    // Elevator cabins: their extent and every floor the element stops at.
    struct Cabin {
        double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
    };
    std::map<std::string, Cabin> cabins;
    svg.beginGroup({{"stroke", "none"}});
    for (std::uint32_t v : shown) {
        present[static_cast<std::size_t>(view.surfaceClass(v))] = true;
        estimated = estimated || (grid.vertices[v].flags & rt::kNavDoorEstimated) != 0;
        if (view.surfaceClass(v) == rt::NavSurfaceClass::Elevator) {
            const rt::NavPoint p = view.position(v);
            Cabin& cabin = cabins[elementOf(v)];
            cabin.x0 = std::min(cabin.x0, p.x), cabin.y0 = std::min(cabin.y0, p.y);
            cabin.x1 = std::max(cabin.x1, p.x), cabin.y1 = std::max(cabin.y1, p.y);
        }
        const rt::NavGridVertex& vertex = grid.vertices[v];
        const rt::NavPoint p = view.position(v);
        std::string colour = options.colouring == NavGridColouring::Importance
                                 ? importanceColour(view.importance(v))
                                 : std::string(classColour(view.surfaceClass(v)));
        if (options.colouring == NavGridColouring::SurfaceClass && (vertex.flags & rt::kNavDoor) != 0) colour = "#e0218a";
        SvgAttributes dot{{"cx", sx(p.x)}, {"cy", sy(p.y)}, {"r", radius}, {"fill", colour}};
        if ((vertex.flags & rt::kNavDoorEstimated) != 0) dot.insert(dot.end(), {{"stroke", "#000000"}, {"stroke-width", "1"}});
        svg.element("circle", dot);
    }
    svg.endGroup();
    for (const auto& [element, cabin] : cabins) {
        std::vector<bool> stops(grid.floorIds.size(), false);
        for (std::uint32_t u = 0; u < grid.vertices.size(); ++u)
            if ((grid.vertices[u].flags & rt::kNavShaft) == 0 && view.surfaceClass(u) == rt::NavSurfaceClass::Elevator &&
                elementOf(u) == element && grid.vertices[u].floorIndex < stops.size())
                stops[grid.vertices[u].floorIndex] = true;
        std::string linked;
        for (std::size_t f = 0; f < stops.size(); ++f)
            if (stops[f]) linked += (linked.empty() ? "" : " ") + grid.floorIds[f];
        const double half = gs / 2;
        svg.element("rect", {{"x", sx(cabin.x0 - half)}, {"y", sy(cabin.y1 + half)}, {"width", number((cabin.x1 - cabin.x0 + gs) * scale)},
                             {"height", number((cabin.y1 - cabin.y0 + gs) * scale)}, {"fill", "none"}, {"stroke", "#5b2a86"},
                             {"stroke-width", "2"}, {"stroke-dasharray", "6,3"}});
        // Above the cabin, or inside it where the picture ends above it.
        const double above = (maxY - cabin.y1 - half) * scale - 4;
        detail::svgLabel(svg, element + " ↕ " + linked, ((cabin.x0 + cabin.x1) / 2 - minX) * scale,
                         above >= 12.0 ? above : (maxY - (cabin.y0 + cabin.y1) / 2) * scale, width, "#2d0f4a");
    }
    std::vector<detail::LegendEntry> legend;
    if (options.colouring == NavGridColouring::Importance) {
        legend.push_back({importanceColour(0.1), "near walls (low importance)", false});
        legend.push_back({importanceColour(1.0), "open space", false});
    } else {
        for (int c = 0; c < rt::kNavSurfaceClassCount; ++c)
            if (present[static_cast<std::size_t>(c)])
                legend.push_back({classColour(static_cast<rt::NavSurfaceClass>(c)),
                                  std::string(toString(static_cast<SurfaceClass>(c))), false});
    }
    if (estimated) legend.push_back({"#e0218a", "estimated door", true});
    const std::string title = "floor " + floorId + ": " + std::to_string(shown.size()) + " vertices, gs " + formatNumber(gs, 2) + " m";
    const double captionHeight = detail::svgCaption(svg, title, legend, planHeight, width);
    svg.setRoot(root(planHeight + captionHeight));
    return svg.finish();
}

}  // namespace libfloor
