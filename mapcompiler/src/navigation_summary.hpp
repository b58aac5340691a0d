// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The "navigation" section of `mapcompiler info --nav`: the walkable surface, navigation mesh
// and navigation grid the building compiles to, with their sizes per floor.

#include <libfloor/diagnostics.hpp>
#include <libfloor/model/building.hpp>
#include <libfloor/nav/nav_grid.hpp>
#include <libfloor/nav/nav_grid_stats.hpp>
#include <libfloor/nav/nav_mesh.hpp>
#include <libfloor/nav/nav_mesh_statistics.hpp>
#include <libfloor/nav/walkable_surface.hpp>

#include <nlohmann/json_fwd.hpp>

#include <ostream>
#include <string>
#include <vector>

namespace libfloor::cli {

struct NavigationOptions {
    WalkableSurfaceOptions surface;
    NavMeshOptions mesh;
    NavGridOptions grid;
    bool pictures = false;  // also render the mesh and the grid of every floor as SVG
};

struct NavigationPicture {
    std::string fileName;  // "nav-mesh-<floor>.svg", "nav-grid-<floor>.svg"
    std::string svg;
};

struct NavigationSummary {
    NavigationOptions options;
    NavMeshStatistics mesh;
    NavGridStats grid;
    std::vector<Diagnostic> diagnostics;  // of the walkable surface, the mesh and the grid
    std::vector<NavigationPicture> pictures;  // in floor order, mesh before grid
};

NavigationSummary summarizeNavigation(const Building& building, const NavigationOptions& options);

nlohmann::ordered_json toJson(const NavigationSummary& summary);
void printNavigation(std::ostream& stream, const NavigationSummary& summary);

}  // namespace libfloor::cli
