// SPDX-License-Identifier: GPL-3.0-or-later
// Our navigation mesh and router side by side with Recast/Detour, from the same building (issue
// 16 point 4): the generated 5 floors x 100 m x 100 m with 50 APs (`mapcompiler generate
// --floors 5 --size 100x100 --aps 50`). Detour gets the 3D building without door leaves (what
// `mapcompiler export --format obj` writes with doorLeaves off), 0.1 m cells, 0.25 m radius, a
// single tile, once with its usual 12 m edge bound and once with our 2 m. Prints per row from one
// run: nav-mesh build time, mesh bytes and polygons, path query median/p95 over the same random
// start/goal pairs (sampled by area on our mesh), and how many cross-floor pairs were connected.
// Our router runs twice: on its search graph of convex polygons (what Router uses) and on the
// former search over the triangles (RouteSearchGraph::Triangles), so old and new come from one run.
// Query times are the thread's CPU time (CLOCK_THREAD_CPUTIME_ID): on a machine shared with
// builds, wall time puts the scheduler's time slices into the p95. Build times are wall time.
//
// Usage: bench_routing_vs_detour [PAIRS]   (default 1000)
#include "detour_reference.hpp"

#include <libfloor/bundle/nav_elements.hpp>
#include <libfloor/generate/building_generator.hpp>
#include <libfloor/geometry/building_mesh.hpp>
#include <libfloor/nav/nav_mesh.hpp>
#include <libfloor/nav/nav_mesh_statistics.hpp>
#include <libfloor/nav/walkable_surface.hpp>

#include <libfloor_rt/nav_mesh_sampler.hpp>
#include <libfloor_rt/routing/router.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include <time.h>

namespace {

using Clock = std::chrono::steady_clock;
using namespace libfloor;

double secondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }
double threadCpuSeconds() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) * 1e-9;
}
double uniform(std::mt19937_64& random) { return static_cast<double>(random() >> 11) * 0x1.0p-53; }

double percentile(std::vector<double> values, double q) {
    if (values.empty()) return 0.0;
    std::sort(values.begin(), values.end());
    return values[std::min(values.size() - 1, static_cast<std::size_t>(q * static_cast<double>(values.size() - 1) + 0.5))];
}

struct Pair {
    rt::NavLocation from, to;
    int fromFloor = 0, toFloor = 0;
    bool crossFloor() const { return fromFloor != toFloor; }
};

struct QueryFigures {
    std::vector<double> milliseconds;
    std::size_t crossFloor = 0, crossFloorConnected = 0, connected = 0;
    double length = 0.0;  // sum over connected pairs
};

void printRow(const char* name, const char* build, const char* size, const QueryFigures& q) {
    char query[64], cross[64], length[32];
    std::snprintf(query, sizeof query, "%.2f / %.2f ms", percentile(q.milliseconds, 0.5), percentile(q.milliseconds, 0.95));
    std::snprintf(cross, sizeof cross, "%zu of %zu", q.crossFloorConnected, q.crossFloor);
    std::snprintf(length, sizeof length, "%.1f m", q.connected ? q.length / static_cast<double>(q.connected) : 0.0);
    std::printf("| %-34s | %-14s | %-26s | %-17s | %-13s | %-11s |\n", name, build, size, query, cross, length);
}

QueryFigures routeOurs(const rt::Router& router, const std::vector<Pair>& pairs) {
    QueryFigures figures;
    for (const Pair& p : pairs) {
        rt::RouteQuery q;
        q.from = {p.from.position.x, p.from.position.y, p.fromFloor, p.from.position.z};
        q.to = {p.to.position.x, p.to.position.y, p.toFloor, p.to.position.z};
        const double t0 = threadCpuSeconds();
        const rt::RouteResult r = router.route(q);
        figures.milliseconds.push_back((threadCpuSeconds() - t0) * 1e3);
        figures.crossFloor += p.crossFloor() ? 1 : 0;
        if (!r.ok()) continue;
        ++figures.connected;
        figures.crossFloorConnected += p.crossFloor() ? 1 : 0;
        figures.length += r.length;
    }
    return figures;
}

QueryFigures routeDetour(bench::DetourReference& detour, const std::vector<Pair>& pairs) {
    QueryFigures figures;
    for (const Pair& p : pairs) {
        const double t0 = threadCpuSeconds();
        const bench::DetourPath path = detour.findPath(p.from.position.x, p.from.position.y, p.from.position.z, p.to.position.x,
                                                       p.to.position.y, p.to.position.z);
        figures.milliseconds.push_back((threadCpuSeconds() - t0) * 1e3);
        figures.crossFloor += p.crossFloor() ? 1 : 0;
        if (!path.found) continue;
        ++figures.connected;
        figures.crossFloorConnected += p.crossFloor() ? 1 : 0;
        figures.length += path.length;
    }
    return figures;
}

}  // namespace

int main(int argc, char** argv) {
    const int pairCount = argc > 1 ? std::max(1, std::atoi(argv[1])) : 1000;
    GeneratorOptions generator;
    generator.floors = 5;
    generator.width = 100.0;
    generator.depth = 100.0;
    generator.accessPoints = 50;
    const Building building = generateBuilding(generator);

    // Ours: walkable surface, then the triangle mesh; then the router's own tables at load time.
    auto t0 = Clock::now();
    const WalkableSurface surface = computeWalkableSurface(building);
    const double surfaceSeconds = secondsSince(t0);
    t0 = Clock::now();
    const NavMesh mesh = buildNavMesh(building, surface);
    const double meshSeconds = secondsSince(t0);
    const NavMeshStatistics statistics = computeNavMeshStatistics(mesh);
    rt::RoutingMap map;
    map.mesh = mesh.view();
    map.elements = navElementsOf(building, mesh);
    for (const rt::NavElement& element : map.elements) map.directions.push_back(rt::travelDirectionOf(element));
    for (const Floor& floor : building.floors) map.floorNames.push_back(floor.id);
    t0 = Clock::now();
    const rt::Router router(map);
    const double routerSeconds = secondsSince(t0);
    rt::RouterSettings triangleSettings;
    triangleSettings.searchGraph = rt::RouteSearchGraph::Triangles;
    const rt::Router triangleRouter(map, triangleSettings);

    // Detour: from the 3D building without door leaves (doors are openings to walk through).
    GeometryOptions geometry;
    geometry.doorLeaves = false;
    t0 = Clock::now();
    const BuildingMesh buildingMesh = buildBuildingMesh(building, geometry);
    const double geometrySeconds = secondsSince(t0);
    std::size_t inputTriangles = 0;
    for (const MeshPart& part : buildingMesh.parts) inputTriangles += part.triangles.size();
    bench::DetourReference detour, detourShortEdges;
    bench::DetourSettings detourSettings;
    const bench::DetourBuild detourBuild = detour.build(buildingMesh, detourSettings);
    detourSettings.maxEdgeLength = 2.0;
    const bench::DetourBuild shortBuild = detourShortEdges.build(buildingMesh, detourSettings);
    for (const bench::DetourBuild* b : {&detourBuild, &shortBuild})
        if (!b->ok) {
            std::printf("Recast/Detour build failed: %s\n", b->error.c_str());
            return 1;
        }

    // The same start/goal pairs for everyone: uniform by area on our mesh.
    const rt::NavMeshSampler sampler(map.mesh);
    std::mt19937_64 random(16);
    std::vector<Pair> pairs;
    for (int i = 0; i < pairCount; ++i) {
        Pair p;
        p.from = sampler.sample(uniform(random), uniform(random), uniform(random));
        p.to = sampler.sample(uniform(random), uniform(random), uniform(random));
        p.fromFloor = map.mesh.triangles[p.from.triangle].floor;
        p.toFloor = map.mesh.triangles[p.to.triangle].floor;
        pairs.push_back(p);
    }

    const QueryFigures detourQueries = routeDetour(detour, pairs);
    const QueryFigures shortQueries = routeDetour(detourShortEdges, pairs);
    const QueryFigures polygonQueries = routeOurs(router, pairs);
    const QueryFigures triangleQueries = routeOurs(triangleRouter, pairs);

    std::printf("generated %d floors x %.0f x %.0f m, %d APs; %d random start/goal pairs (seed 16)\n", generator.floors, generator.width,
                generator.depth, generator.accessPoints, pairCount);
    std::printf("Detour input: %zu triangles of the 3D building without door leaves (built in %.2f s, not counted below); "
                "cells %.2f x %.2f m, radius %.2f m, climb %.2f m, single tile\n",
                inputTriangles, geometrySeconds, detourSettings.cellSize, detourSettings.cellHeight, detourSettings.agentRadius,
                detourSettings.agentMaxClimb);
    std::printf("ours: walkable surface %.2f s + mesh %.2f s; router load %.1f ms (search graph of %zu convex polygons over %zu triangles)\n",
                surfaceSeconds, meshSeconds, routerSeconds * 1e3, router.searchPolygonCount(), statistics.triangles);
    std::printf("| %-34s | %-14s | %-26s | %-17s | %-13s | %-11s |\n", "", "nav-mesh build", "mesh size", "query median/p95",
                "cross-floor", "mean length");
    std::printf("|%s|%s|%s|%s|%s|%s|\n", std::string(36, '-').c_str(), std::string(16, '-').c_str(), std::string(28, '-').c_str(),
                std::string(19, '-').c_str(), std::string(15, '-').c_str(), std::string(13, '-').c_str());
    char build[32], size[64];
    std::snprintf(build, sizeof build, "%.2f s", detourBuild.seconds);
    std::snprintf(size, sizeof size, "%.2f MB (%d polygons)", static_cast<double>(detourBuild.bytes) / 1e6, detourBuild.polygons);
    printRow("Recast/Detour (12 m max edge)", build, size, detourQueries);
    std::snprintf(build, sizeof build, "%.2f s", shortBuild.seconds);
    std::snprintf(size, sizeof size, "%.2f MB (%d polygons)", static_cast<double>(shortBuild.bytes) / 1e6, shortBuild.polygons);
    printRow("Recast/Detour (2 m max edge)", build, size, shortQueries);
    std::snprintf(build, sizeof build, "%.2f s", surfaceSeconds + meshSeconds);
    std::snprintf(size, sizeof size, "%.2f MB (%zu triangles)", static_cast<double>(statistics.bytes) / 1e6, statistics.triangles);
    printRow("us, before: A* over triangles", build, size, triangleQueries);
    printRow("us: A* over convex polygons", build, size, polygonQueries);
    return 0;
}
