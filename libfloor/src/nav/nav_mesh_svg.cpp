// SPDX-License-Identifier: GPL-3.0-or-later
#include <libfloor/nav/nav_mesh_svg.hpp>

#include "nav/nav_svg_legend.hpp"

#include <algorithm>
#include <array>
#include <limits>

namespace libfloor {
namespace {

const char* fillOf(std::uint8_t surfaceClass) {
    switch (static_cast<SurfaceClass>(surfaceClass)) {
        case SurfaceClass::Floor: return "#d9e6f2";
        case SurfaceClass::Stair: return "#f2a65a";
        case SurfaceClass::Landing: return "#f7d08a";
        case SurfaceClass::Door: return "#7cc47f";
        case SurfaceClass::Outdoor: return "#c8e6a0";
        case SurfaceClass::Elevator: return "#b58ad9";
        case SurfaceClass::Escalator: return "#e57373";
        case SurfaceClass::Ramp: return "#4db6ac";  // apart from the landing's yellow
    }
    return "#cccccc";
}

bool isStairLike(std::uint8_t surfaceClass) {
    const auto c = static_cast<SurfaceClass>(surfaceClass);
    return c == SurfaceClass::Stair || c == SurfaceClass::Landing || c == SurfaceClass::Ramp || c == SurfaceClass::Escalator;
}

using detail::svgNumber;

// One element per line, no XML declaration.
constexpr SvgDocumentOptions kFlat{.xmlDeclaration = false, .layout = SvgLayout::Flat};

std::string trianglePoints(const NavMesh& mesh, const rt::NavTriangle& t, double x0, double y1, double margin, double s) {
    std::string points;
    for (int k = 0; k < 3; ++k) {
        const rt::NavVertex& v = mesh.vertices[t.v[k]];
        const double x = v.x, y = v.y;
        points += svgNumber((x - x0 + margin) * s) + "," + svgNumber((y1 - y + margin) * s) + (k < 2 ? " " : "");
    }
    return points;
}

}  // namespace

std::string renderNavMeshSvg(const NavMesh& mesh, const std::string& floorId, double pixelsPerMetre) {
    const auto found = std::find(mesh.floorIds.begin(), mesh.floorIds.end(), floorId);
    if (found == mesh.floorIds.end() || !(pixelsPerMetre > 0.0))
        return SvgDocument({{"width", "1"}, {"height", "1"}}, kFlat).finish();
    const auto floor = static_cast<std::uint16_t>(found - mesh.floorIds.begin());
    double x0 = std::numeric_limits<double>::max(), y0 = x0, x1 = std::numeric_limits<double>::lowest(), y1 = x1;
    for (const rt::NavTriangle& t : mesh.triangles)
        if (t.floor == floor)
            for (std::uint32_t v : t.v) {
                x0 = std::min<double>(x0, mesh.vertices[v].x);
                y0 = std::min<double>(y0, mesh.vertices[v].y);
                x1 = std::max<double>(x1, mesh.vertices[v].x);
                y1 = std::max<double>(y1, mesh.vertices[v].y);
            }
    if (x0 > x1) x0 = y0 = x1 = y1 = 0.0;
    const double margin = 1.0;
    const double s = pixelsPerMetre;
    auto px = [&](double x) { return svgNumber((x - x0 + margin) * s); };
    auto py = [&](double y) { return svgNumber((y1 - y + margin) * s); };  // y up in the plan
    const double width = (x1 - x0 + 2 * margin) * s, planHeight = (y1 - y0 + 2 * margin) * s;

    // Stairs arriving from another floor (they belong to their lower floor), faint underneath,
    // so that one sees where they join this one.
    std::vector<bool> arriving(mesh.elementIds.size(), false);
    for (const rt::NavTriangle& t : mesh.triangles)
        if (t.floor == floor)
            for (std::int32_t n : t.neighbour)
                if (n >= 0 && mesh.triangles[static_cast<std::size_t>(n)].floor != floor &&
                    isStairLike(mesh.triangles[static_cast<std::size_t>(n)].surfaceClass))
                    arriving[mesh.triangles[static_cast<std::size_t>(n)].element] = true;
    SvgDocument svg({}, kFlat);
    svg.element("rect", {{"width", "100%"}, {"height", "100%"}, {"fill", "white"}});
    svg.beginGroup({{"stroke", "#999999"}, {"stroke-width", "0.5"}, {"fill-opacity", "0.35"}, {"stroke-dasharray", "2,2"}});
    for (const rt::NavTriangle& t : mesh.triangles) {
        if (t.floor == floor || !arriving[t.element] || !isStairLike(t.surfaceClass)) continue;
        svg.element("polygon", {{"fill", fillOf(t.surfaceClass)}, {"points", trianglePoints(mesh, t, x0, y1, margin, s)}});
    }
    svg.endGroup();
    svg.beginGroup({{"stroke", "#555555"}, {"stroke-width", "0.5"}, {"stroke-linejoin", "round"}});
    std::size_t count = 0;
    std::array<bool, 256> present{};
    for (const rt::NavTriangle& t : mesh.triangles) {
        if (t.floor != floor) continue;
        ++count;
        present[t.surfaceClass] = true;
        svg.element("polygon", {{"fill", fillOf(t.surfaceClass)}, {"points", trianglePoints(mesh, t, x0, y1, margin, s)}});
    }
    svg.endGroup();
    // Boundary edges (walls, obstacles) drawn bold so that gaps show.
    svg.beginGroup({{"stroke", "black"}, {"stroke-width", "1.5"}});
    for (const rt::NavTriangle& t : mesh.triangles) {
        if (t.floor != floor) continue;
        for (int k = 0; k < 3; ++k)
            if (t.neighbour[k] < 0) {
                const rt::NavVertex& a = mesh.vertices[t.v[k]];
                const rt::NavVertex& b = mesh.vertices[t.v[(k + 1) % 3]];
                svg.element("line", {{"x1", px(a.x)}, {"y1", py(a.y)}, {"x2", px(b.x)}, {"y2", py(b.y)}});
            }
    }
    svg.endGroup();
    // Elevator stops on this floor: outline the cabin and name the floors it links.
    for (std::size_t i = 0; i < mesh.elevatorStops.size(); ++i) {
        const rt::NavElevatorStop& stop = mesh.elevatorStops[i];
        if (stop.floor != floor || stop.cabinCount == 0) continue;
        double cx0 = std::numeric_limits<double>::max(), cy0 = cx0, cx1 = std::numeric_limits<double>::lowest(), cy1 = cx1;
        for (std::uint32_t k = 0; k < stop.cabinCount; ++k)
            for (std::uint32_t v : mesh.triangles[mesh.cabinTriangles[stop.firstCabin + k]].v) {
                cx0 = std::min<double>(cx0, mesh.vertices[v].x);
                cy0 = std::min<double>(cy0, mesh.vertices[v].y);
                cx1 = std::max<double>(cx1, mesh.vertices[v].x);
                cy1 = std::max<double>(cy1, mesh.vertices[v].y);
            }
        std::string linked;
        for (const rt::NavElevatorStop& other : mesh.elevatorStops)
            if (other.element == stop.element) linked += (linked.empty() ? "" : " ") + mesh.floorIds[other.floor];
        svg.element("rect", {{"x", px(cx0)}, {"y", py(cy1)}, {"width", svgNumber((cx1 - cx0) * s)}, {"height", svgNumber((cy1 - cy0) * s)},
                             {"fill", "none"}, {"stroke", "#5b2a86"}, {"stroke-width", "3"}, {"stroke-dasharray", "6,3"}});
        // Above the cabin, kept inside the picture: cabins are often narrower than their label.
        detail::svgLabel(svg, mesh.elementIds[stop.element] + " ↕ " + linked, ((cx0 - x0 + margin) + (cx1 - x0 + margin)) / 2 * s,
                         (y1 - cy1 + margin) * s - 5, width, "#2d0f4a");
    }
    std::vector<detail::LegendEntry> legend;
    for (int c = 0; c < rt::kNavSurfaceClassCount; ++c)
        if (present[static_cast<std::size_t>(c)])
            legend.push_back({fillOf(static_cast<std::uint8_t>(c)), std::string(toString(static_cast<SurfaceClass>(c))), false});
    const double captionHeight =
        detail::svgCaption(svg, "floor " + floorId + ": " + std::to_string(count) + " triangles", legend, planHeight, width);
    const std::string widthText = svgNumber(width), heightText = svgNumber(planHeight + captionHeight);
    svg.setRoot({{"width", widthText}, {"height", heightText}, {"viewBox", "0 0 " + widthText + " " + heightText}});
    return svg.finish();
}

}  // namespace libfloor
