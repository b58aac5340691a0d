// SPDX-License-Identifier: GPL-3.0-or-later
#include "navigation_summary.hpp"

#include "output.hpp"

#include <libfloor/io/number_format.hpp>
#include <libfloor/nav/nav_grid_svg.hpp>
#include <libfloor/nav/nav_mesh_svg.hpp>
#include <libfloor/nav/walkable_surface.hpp>

#include <nlohmann/json.hpp>

namespace libfloor::cli {

namespace {

// Human output rounds sizes and areas; --json keeps the exact values.
std::string fixed(double value, int digits) { return libfloor::formatNumber(value, digits); }

std::string kib(std::size_t bytes) { return fixed(static_cast<double>(bytes) / 1024.0, 1) + " KiB"; }

// The thesis's own buildings (Tables 6.15 and 6.16) cost about 61 B per mesh triangle and
// 60 B per grid vertex; printing ours per element lets a reader compare at a glance.
double perElement(std::size_t bytes, std::size_t count) {
    return count == 0 ? 0.0 : static_cast<double>(bytes) / static_cast<double>(count);
}

}  // namespace

NavigationSummary summarizeNavigation(const Building& building, const NavigationOptions& options) {
    NavigationSummary summary;
    summary.options = options;
    const WalkableSurface surface = computeWalkableSurface(building, options.surface);
    const NavMesh mesh = buildNavMesh(building, surface, options.mesh);
    const NavGrid grid = buildNavGrid(building, surface, options.grid);
    summary.mesh = computeNavMeshStatistics(mesh);
    summary.grid = navGridStats(grid);
    for (const auto* list : {&surface.diagnostics, &mesh.diagnostics, &grid.diagnostics})
        summary.diagnostics.insert(summary.diagnostics.end(), list->begin(), list->end());
    if (options.pictures)
        for (const Floor& floor : building.floors) {
            summary.pictures.push_back({"nav-mesh-" + floor.id + ".svg", renderNavMeshSvg(mesh, floor.id)});
            NavGridSvgOptions gridPicture;
            gridPicture.surface = &surface;
            summary.pictures.push_back({"nav-grid-" + floor.id + ".svg", renderNavGridSvg(grid, floor.id, gridPicture)});
        }
    return summary;
}

nlohmann::ordered_json toJson(const NavigationSummary& summary) {
    nlohmann::ordered_json mesh;
    mesh["clearance"] = summary.options.surface.clearance;
    mesh["maxEdgeLength"] = summary.options.mesh.maxEdgeLength;
    mesh["triangles"] = summary.mesh.triangles;
    mesh["vertices"] = summary.mesh.vertices;
    mesh["elevatorStops"] = summary.mesh.elevatorStops;
    mesh["area"] = summary.mesh.area;
    mesh["bytes"] = summary.mesh.bytes;
    mesh["rows"] = nlohmann::ordered_json::array();
    for (const NavMeshStatisticsRow& row : summary.mesh.rows) {
        mesh["rows"].push_back({{"floor", row.floorId},
                                {"class", std::string(toString(row.surfaceClass))},
                                {"triangles", row.triangles},
                                {"vertices", row.vertices},
                                {"area", row.area},
                                {"bytes", row.bytes}});
    }
    nlohmann::ordered_json grid;
    grid["spacing"] = summary.grid.spacing;
    grid["verticalSpacing"] = summary.grid.verticalSpacing;
    grid["vertices"] = summary.grid.vertices;
    grid["edges"] = summary.grid.edges;
    grid["bytes"] = summary.grid.bytes;
    grid["floors"] = nlohmann::ordered_json::array();
    for (const NavGridFloorStats& floor : summary.grid.floors) {
        grid["floors"].push_back({{"floor", floor.floorId},
                                  {"vertices", floor.vertices},
                                  {"edges", floor.edges},
                                  {"doorVertices", floor.doorVertices},
                                  {"stairVertices", floor.stairVertices},
                                  {"elevatorVertices", floor.elevatorVertices},
                                  {"bytes", floor.bytes}});
    }
    return {{"mesh", mesh}, {"grid", grid}};
}

void printNavigation(std::ostream& stream, const NavigationSummary& summary) {
    const NavMeshStatistics& mesh = summary.mesh;
    stream << "navigation mesh (clearance " << formatNumber(summary.options.surface.clearance) << " m, max edge "
           << formatNumber(summary.options.mesh.maxEdgeLength) << " m): " << mesh.triangles << " triangles, "
           << mesh.vertices << " vertices, " << fixed(mesh.area, 1) << " m2, " << mesh.elevatorStops
           << " elevator stops, " << kib(mesh.bytes) << " (" << fixed(perElement(mesh.bytes, mesh.triangles), 1)
           << " B per triangle)\n";
    for (const NavMeshStatisticsRow& row : mesh.rows) {
        stream << "  " << row.floorId << ' ' << toString(row.surfaceClass) << ": " << row.triangles << " triangles, "
               << row.vertices << " vertices, " << fixed(row.area, 1) << " m2, " << kib(row.bytes) << '\n';
    }
    const NavGridStats& grid = summary.grid;
    stream << "navigation grid (spacing " << fixed(grid.spacing, 3) << " m, vertical " << fixed(grid.verticalSpacing, 3)
           << " m): " << grid.vertices << " vertices, " << grid.edges << " edges, " << kib(grid.bytes) << " ("
           << fixed(perElement(grid.bytes, grid.vertices), 1) << " B per vertex)\n";
    for (const NavGridFloorStats& floor : grid.floors) {
        stream << "  " << floor.floorId << ": " << floor.vertices << " vertices, " << floor.edges << " edges, "
               << floor.doorVertices << " at doors, " << floor.stairVertices << " on stairs, " << floor.elevatorVertices
               << " in elevators, " << kib(floor.bytes) << '\n';
    }
}

}  // namespace libfloor::cli
