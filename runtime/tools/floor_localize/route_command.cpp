// SPDX-License-Identifier: Apache-2.0
// floor-localize route: a route between two points or places of a map bundle, with instructions
// a person can follow, as text or JSON, optionally drawn over the floor plans as SVG.

#include <libfloor_rt/bundle_reader.hpp>
#include <libfloor_rt/map_bundle.hpp>
#include <libfloor_rt/number_format.hpp>
#include <libfloor_rt/plots/svg_document.hpp>
#include <libfloor_rt/routing/route_instructions.hpp>
#include <libfloor_rt/routing/route_places.hpp>
#include <libfloor_rt/routing/router.hpp>

#include "exit_code.hpp"
#include "tool_output.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace {

using libfloor::rt::tool::ExitCode;
using libfloor::rt::tool::exitCodeOf;

using libfloor::rt::tool::jsonString;
using libfloor::rt::tool::saveAtomically;

using namespace libfloor::rt;

struct RouteOptions {
    std::string bundle;
    std::string from;
    std::string to;
    std::string profile = "default";
    std::vector<std::string> avoid;
    bool allowRestricted = false;
    bool json = false;
    std::string plot;
};

// One panel per floor the route touches, stacked top to bottom from the highest floor; walls,
// doors and areas from the bundle's display geometry, the route in red.
std::string routeSvg(const MapBundle& bundle, const Router& router, const RouteResult& route) {
    std::set<int> floors;
    for (const RoutePoint& p : route.points) floors.insert(p.floor);
    // A stair stretch carries its lower floor: include the floor it leads to as well.
    for (std::size_t i = 0; i + 1 < route.points.size(); ++i) floors.insert(route.points[i + 1].floor);
    const BundleDisplay& display = bundle.display();
    double minX = std::numeric_limits<double>::max(), minY = minX, maxX = std::numeric_limits<double>::lowest(), maxY = maxX;
    auto grow = [&](double x, double y) {
        minX = std::min(minX, x);
        minY = std::min(minY, y);
        maxX = std::max(maxX, x);
        maxY = std::max(maxY, y);
    };
    for (const DisplayPolygon& polygon : display.polygons)
        if (floors.count(polygon.floor))
            for (const auto& [x, y] : polygon.points) grow(x, y);
    for (const DisplayWall& wall : display.walls)
        if (floors.count(wall.floor)) {
            grow(wall.x0, wall.y0);
            grow(wall.x1, wall.y1);
        }
    for (const RoutePoint& p : route.points) grow(p.x, p.y);
    const double margin = 1.0, scale = 20.0, title = 28.0;
    minX -= margin;
    minY -= margin;
    maxX += margin;
    maxY += margin;
    const double panelWidth = (maxX - minX) * scale, panelHeight = (maxY - minY) * scale + title;
    // Whole pixels for the picture's size, 0.1 px for what is drawn: the same bytes on every run and platform.
    SvgDocument svg({{"width", formatNumber(panelWidth, 0)}, {"height", formatNumber(panelHeight * static_cast<double>(floors.size()), 0)}},
                    {.xmlDeclaration = false, .layout = SvgLayout::Flat});
    svg.element("rect", {{"width", "100%"}, {"height", "100%"}, {"fill", "white"}});
    int panel = 0;
    for (auto it = floors.rbegin(); it != floors.rend(); ++it, ++panel) {
        const int floor = *it;
        const double top = panel * panelHeight;
        auto sx = [&](double x) { return formatNumber((x - minX) * scale, 1); };
        auto sy = [&](double y) { return formatNumber(top + title + (maxY - y) * scale, 1); };
        auto line = [&](double x0, double y0, double x1, double y1) -> SvgAttributes {
            return {{"x1", sx(x0)}, {"y1", sy(y0)}, {"x2", sx(x1)}, {"y2", sy(y1)}};
        };
        auto with = [](SvgAttributes attributes, const SvgAttributes& more) {
            attributes.insert(attributes.end(), more.begin(), more.end());
            return attributes;
        };
        svg.beginGroup({});
        svg.textElement("text", {{"x", "8"}, {"y", formatNumber(top + 20, 0)}, {"font-family", "sans-serif"}, {"font-size", "16"}},
                        router.floorLabel(floor));
        static const char* kFill[] = {"#eeeeee", "#ffffff", "#dff2d8", "#f6dcb4", "#cfe0f5"};
        for (const DisplayPolygon& polygon : display.polygons) {
            if (polygon.floor != floor || polygon.points.size() < 3) continue;
            std::string points;
            for (const auto& [x, y] : polygon.points) points += sx(x) + ',' + sy(y) + ' ';
            svg.element("polygon", {{"fill", kFill[std::min<int>(polygon.role, 4)]}, {"stroke", "#bbbbbb"}, {"stroke-width", "0.5"},
                                    {"points", points}});
        }
        for (const DisplayWall& wall : display.walls) {
            if (wall.floor != floor) continue;
            svg.element("line", with(line(wall.x0, wall.y0, wall.x1, wall.y1),
                                     {{"stroke", wall.kind == 2 ? "#6fa8dc" : "#333333"},
                                      {"stroke-width", formatNumber(std::max(1.0, static_cast<double>(wall.thickness) * scale), 1)}}));
        }
        for (const DisplayOpening& opening : display.openings) {
            if (opening.floor != floor || !opening.isDoor) continue;
            svg.element("line", with(line(opening.x0, opening.y0, opening.x1, opening.y1), {{"stroke", "#ffffff"}, {"stroke-width", "6"}}));
        }
        for (const BundlePlace& place : bundle.places()) {
            if (place.floor != floor || place.name.empty()) continue;
            svg.textElement("text", {{"x", sx(place.x)}, {"y", sy(place.y)}, {"font-family", "sans-serif"}, {"font-size", "9"},
                                     {"fill", "#777777"}, {"text-anchor", "middle"}},
                            place.name);
        }
        // The route on this floor: stretches that start or end on it (stairs show on both).
        svg.beginGroup({{"fill", "none"}, {"stroke", "#d62728"}, {"stroke-width", "3"}, {"stroke-linejoin", "round"}});
        for (std::size_t i = 0; i + 1 < route.points.size(); ++i) {
            const RoutePoint &a = route.points[i], &b = route.points[i + 1];
            if (a.move == RouteMove::Elevator || (a.floor != floor && b.floor != floor)) continue;
            svg.element("line", line(a.x, a.y, b.x, b.y));
        }
        svg.endGroup();
        auto marker = [&](const RoutePoint& p, const char* colour) {
            if (p.floor != floor) return;
            svg.element("circle", {{"cx", sx(p.x)}, {"cy", sy(p.y)}, {"r", "6"}, {"fill", colour}, {"stroke", "white"}, {"stroke-width", "1.5"}});
        };
        for (std::size_t i = 0; i + 1 < route.points.size(); ++i)
            if (route.points[i].move == RouteMove::Elevator) {
                marker(route.points[i], "#1f77b4");
                marker(route.points[i + 1], "#1f77b4");
            }
        marker(route.points.front(), "#2ca02c");
        marker(route.points.back(), "#d62728");
        svg.endGroup();
    }
    return svg.finish();
}

ExitCode runRouteCommand(const RouteOptions& options) {
    BundleFile file;
    if (const Status status = file.open(options.bundle); status != Status::Ok) {
        std::fprintf(stderr, "floor-localize route: cannot read %s: %s\n", options.bundle.c_str(), std::string(toString(status)).c_str());
        return exitCodeOf(status);
    }
    MapBundle bundle;
    if (const Status status = bundle.open(file.bytes()); status != Status::Ok) {
        std::fprintf(stderr, "floor-localize route: %s: %s: %s\n", options.bundle.c_str(), std::string(toString(status)).c_str(),
                     bundle.detail().c_str());
        return exitCodeOf(status);
    }
    const std::optional<RouteProfile> profile = routeProfileFromName(options.profile);
    if (!profile) {
        std::fprintf(stderr, "floor-localize route: unknown profile '%s' (default, step-free, avoid-escalators)\n", options.profile.c_str());
        return ExitCode::UsageError;
    }
    const ResolvedEndpoint from = resolveRouteEndpoint(options.from, bundle.places(), bundle.metadata().floors);
    const ResolvedEndpoint to = resolveRouteEndpoint(options.to, bundle.places(), bundle.metadata().floors);
    if (!from.ok || !to.ok) {
        if (!from.ok) std::fprintf(stderr, "floor-localize route: --from: %s\n", from.message.c_str());
        if (!to.ok) std::fprintf(stderr, "floor-localize route: --to: %s\n", to.message.c_str());
        return ExitCode::UsageError;
    }
    const Router router = Router::fromBundle(bundle);
    RouteQuery query;
    query.from = from.endpoint;
    query.to = to.endpoint;
    query.profile = *profile;
    query.closedElements = options.avoid;
    query.allowRestricted = options.allowRestricted;
    const RouteResult route = router.route(query);
    const std::vector<RouteInstruction> instructions =
        describeRoute(router, route, bundle.places(), to.place ? to.label : std::string());

    if (options.json) {
        std::printf("{\n  \"from\": %s,\n  \"to\": %s,\n  \"profile\": %s,\n  \"status\": %s,\n  \"message\": %s,\n",
                    jsonString(from.label).c_str(), jsonString(to.label).c_str(), jsonString(toString(*profile)).c_str(),
                    jsonString(toString(route.status)).c_str(), jsonString(route.message).c_str());
        std::printf("  \"length_m\": %s,\n  \"time_s\": %s,\n  \"points\": [", formatNumber(route.length, 3).c_str(),
                    formatNumber(route.time, 1).c_str());
        for (std::size_t i = 0; i < route.points.size(); ++i) {
            const RoutePoint& p = route.points[i];
            const std::string element = p.element < router.map().elements.size() ? router.map().elements[p.element].id : std::string();
            std::printf("%s\n    {\"x\": %s, \"y\": %s, \"z\": %s, \"floor\": %u, \"move\": %s, \"element\": %s}", i ? "," : "",
                        formatNumber(p.x, 3).c_str(), formatNumber(p.y, 3).c_str(), formatNumber(p.z, 3).c_str(),
                        static_cast<unsigned>(p.floor), jsonString(toString(p.move)).c_str(), jsonString(element).c_str());
        }
        std::printf("%s],\n  \"instructions\": [", route.points.empty() ? "" : "\n  ");
        for (std::size_t i = 0; i < instructions.size(); ++i)
            std::printf("%s\n    {\"text\": %s, \"point\": %zu, \"floor\": %u, \"distance_m\": %s}", i ? "," : "",
                        jsonString(instructions[i].text).c_str(), instructions[i].point, static_cast<unsigned>(instructions[i].floor),
                        formatNumber(instructions[i].distance, 1).c_str());
        std::printf("%s]\n}\n", instructions.empty() ? "" : "\n  ");
    } else if (route.ok()) {
        std::printf("route:   %s -> %s (%s)\n", from.label.c_str(), to.label.c_str(), std::string(toString(*profile)).c_str());
        std::printf("length:  %s m, about %s s\n", formatNumber(route.length, 1).c_str(), formatNumber(route.time, 0).c_str());
        for (std::size_t i = 0; i < instructions.size(); ++i) std::printf("%3zu. %s\n", i + 1, instructions[i].text.c_str());
    }
    if (!route.ok()) {
        std::fprintf(stderr, "floor-localize route: %s\n", route.message.c_str());
        // An unknown closed element or floor is a bad argument; the rest is a map without that route.
        return route.status == RouteStatus::BadQuery ? ExitCode::UsageError : ExitCode::NoRoute;
    }
    if (!options.plot.empty()) {
        std::string error;
        if (!saveAtomically(options.plot, routeSvg(bundle, router, route), error)) {
            std::fprintf(stderr, "floor-localize route: %s\n", error.c_str());
            return ExitCode::OutputError;
        }
    }
    return ExitCode::Ok;
}

}  // namespace

void addRouteCommand(CLI::App& app) {
    auto options = std::make_shared<RouteOptions>();
    CLI::App* cmd = app.add_subcommand("route", "A route with instructions between two points or places of a map bundle");
    cmd->add_option("--bundle", options->bundle, "Map bundle (*.floorbundle)")->required()->check(CLI::ExistingFile);
    cmd->add_option("--from", options->from, "Start: X,Y,FLOOR (floor index, id or name) or a room or POI name/id")->required();
    cmd->add_option("--to", options->to, "Destination: X,Y,FLOOR or a room or POI name/id")->required();
    cmd->add_option("--profile", options->profile, "default, step-free or avoid-escalators")
        ->check(CLI::IsMember({"default", "step-free", "avoid-escalators"}));
    cmd->add_option("--avoid", options->avoid, "Element ids closed for this route (an elevator out of service, a door)");
    cmd->add_flag("--allow-restricted", options->allowRestricted, "May pass restricted (staff only) areas");
    cmd->add_flag("--json", options->json, "Print the route as JSON");
    cmd->add_option("--plot", options->plot, "Write an SVG of the floors with the route");
    cmd->callback([options]() {
        const libfloor::rt::tool::ExitCode rc = runRouteCommand(*options);
        if (rc != libfloor::rt::tool::ExitCode::Ok) throw CLI::RuntimeError(libfloor::rt::tool::toInt(rc));
    });
}
