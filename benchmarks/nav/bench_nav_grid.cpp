// SPDX-License-Identifier: GPL-3.0-or-later
// Navigation grid build time, size and memory for the office and museum samples and the generated
// 5-floor 100 m x 100 m building, at gs = 0.2, 0.25, 0.3 and 0.5 m (compare thesis Tables
// 6.15/6.16: ~60 B per vertex, ~200 000 vertices per 100 m x 100 m floor at gs = 20 cm).
// Usage: bench_nav_grid [svg-output-dir]  (writes one picture per floor of the samples at 25 cm)
// Measured 2026-12 (RelWithDebInfo, 2 shared cores), generated building at gs 20 cm: 1 016 488
// vertices (205 592 on the largest floor), 48.6 MiB (50.2 B per vertex), built in 3.0-3.3 s after
// the walkable surface (11.7 s), peak RSS 219 MiB; office 27 258 vertices / 1.36 MiB, museum
// 40 243 / 2.01 MiB at 20 cm.

#include "common/process_memory.hpp"

#include <libfloor/generate/building_generator.hpp>
#include <libfloor/io/floorplan_json.hpp>
#include <libfloor/nav/nav_grid.hpp>
#include <libfloor/nav/nav_grid_stats.hpp>
#include <libfloor/nav/nav_grid_svg.hpp>
#include <libfloor/nav/walkable_surface.hpp>

#include <chrono>
#include <cstdio>
#include <string>

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// Peak resident memory, printed after each build: it bounds what building the structure costs
// beyond the structure itself.
using libfloor::bench::peakResidentMiB;

void run(const char* name, const libfloor::Building& building, const std::string& svgDir) {
    using namespace libfloor;
    auto start = Clock::now();
    const WalkableSurface surface = computeWalkableSurface(building);
    std::printf("%-10s walkable surface: %zu regions in %.2f s\n", name, surface.regions.size(), secondsSince(start));
    for (double gs : {0.2, 0.25, 0.3, 0.5}) {
        NavGridOptions options;
        options.spacing = gs;
        start = Clock::now();
        const NavGrid grid = buildNavGrid(building, surface, options);
        const double seconds = secondsSince(start);
        const NavGridStats stats = navGridStats(grid);
        std::size_t largestFloor = 0;
        for (const NavGridFloorStats& floor : stats.floors) largestFloor = std::max(largestFloor, floor.vertices);
        std::printf("%-10s gs %.2f m: %8zu vertices (max %7zu per floor), %8zu edges, %5.2f neighbours, "
                    "%7.2f MiB, %4.1f B/vertex, built in %6.3f s, %zu diagnostics, peak RSS so far %.0f MiB\n",
                    name, gs, stats.vertices, largestFloor, stats.edges, stats.meanNeighbours,
                    static_cast<double>(stats.bytes) / (1024.0 * 1024.0), stats.bytesPerVertex, seconds,
                    grid.diagnostics.size(), peakResidentMiB());
        if (!svgDir.empty() && gs == 0.25)
            for (const Floor& floor : building.floors) {
                NavGridSvgOptions svg;
                svg.surface = &surface;
                std::ofstream(svgDir + "/nav_grid_" + name + "_" + floor.id + ".svg") << renderNavGridSvg(grid, floor.id, svg);
            }
    }
}

}  // namespace

int main(int argc, char** argv) {
    using namespace libfloor;
    const std::string svgDir = argc > 1 ? argv[1] : "";
    for (const char* sample : {"office", "museum"}) {
        LoadResult loaded = loadFloorplan(std::string(FLOOR_SOURCE_DIR) + "/samples/" + sample + "/" + sample + ".floorplan.json");
        if (!loaded.building) {
            std::fprintf(stderr, "cannot load the %s sample\n", sample);
            return 1;
        }
        run(sample, *loaded.building, svgDir);
    }
    GeneratorOptions generated;
    generated.floors = 5;
    generated.width = 100.0;
    generated.depth = 100.0;
    generated.accessPoints = 50;
    run("generated", generateBuilding(generated), svgDir);
    return 0;
}
