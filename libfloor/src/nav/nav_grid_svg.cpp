// SPDX-License-Identifier: GPL-3.0-or-later
#include <libfloor/nav/nav_grid_svg.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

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

std::string importanceColour(double iota) {
    const double t = std::clamp(iota, 0.0, 1.0);
    const int red = static_cast<int>(std::lround(140 + 115 * t));
    const int green = static_cast<int>(std::lround(20 + 215 * t));
    const int blue = static_cast<int>(std::lround(20 + 120 * t * t));
    char text[8];
    std::snprintf(text, sizeof text, "#%02x%02x%02x", red, green, blue);
    return text;
}

std::string number(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3f", value);
    return text;
}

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

    std::string svg;
    svg += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    svg += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + number((maxX - minX) * scale) + "\" height=\"" +
           number((maxY - minY) * scale) + "\" viewBox=\"0 0 " + number((maxX - minX) * scale) + " " +
           number((maxY - minY) * scale) + "\">\n";
    svg += "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n";
    if (found == grid.floorIds.end()) {
        svg += "<text x=\"4\" y=\"16\" font-size=\"12\">no floor '" + floorId + "' in this navigation grid</text>\n</svg>\n";
        return svg;
    }
    if (options.surface) {
        svg += "<g fill=\"#e8e8e8\" stroke=\"#b0b0b0\" stroke-width=\"0.5\" fill-rule=\"evenodd\">\n";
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
            svg += "<path d=\"" + path + "\"/>\n";
        }
        svg += "</g>\n";
    }
    if (options.drawEdges) {
        svg += "<g stroke=\"#9a9a9a\" stroke-width=\"" + number(std::max(0.5, 0.012 * scale)) + "\">\n";
        const auto floor = grid.vertices[shown.front()].floorIndex;
        for (std::uint32_t v : shown)
            for (std::uint32_t u : view.neighboursOf(v)) {
                if (u < v || grid.vertices[u].floorIndex != floor || (grid.vertices[u].flags & rt::kNavShaft) != 0) continue;
                const rt::NavPoint p = view.position(v), q = view.position(u);
                svg += "<line x1=\"" + sx(p.x) + "\" y1=\"" + sy(p.y) + "\" x2=\"" + sx(q.x) + "\" y2=\"" + sy(q.y) + "\"/>\n";
            }
        svg += "</g>\n";
    }
    const std::string radius = number(gs * 0.2 * scale);
    svg += "<g stroke=\"none\">\n";
    for (std::uint32_t v : shown) {
        const rt::NavGridVertex& vertex = grid.vertices[v];
        const rt::NavPoint p = view.position(v);
        std::string colour = options.colouring == NavGridColouring::Importance
                                 ? importanceColour(view.importance(v))
                                 : std::string(classColour(view.surfaceClass(v)));
        if (options.colouring == NavGridColouring::SurfaceClass && (vertex.flags & rt::kNavDoor) != 0) colour = "#e0218a";
        svg += "<circle cx=\"" + sx(p.x) + "\" cy=\"" + sy(p.y) + "\" r=\"" + radius + "\" fill=\"" + colour + "\"";
        if ((vertex.flags & rt::kNavDoorEstimated) != 0) svg += " stroke=\"#000000\" stroke-width=\"1\"";
        svg += "/>\n";
    }
    svg += "</g>\n</svg>\n";
    return svg;
}

}  // namespace libfloor
