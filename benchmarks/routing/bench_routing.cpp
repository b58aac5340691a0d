// SPDX-License-Identifier: GPL-3.0-or-later
// Routing: query time on the large generated building (5 floors x 100 m x 100 m) and the
// samples, per profile; the cost of a destination field (once per destination) and of reading
// it per particle; Dijkstra over the navigation grid with (3.31). Aim: a route in under 10 ms.
#include <libfloor/bundle/map_build.hpp>
#include <libfloor/generate/building_generator.hpp>
#include <libfloor/io/floorplan_json.hpp>
#include <libfloor/nav/nav_grid.hpp>
#include <libfloor/nav/walkable_surface.hpp>

#include <libfloor_rt/map_bundle.hpp>
#include <libfloor_rt/nav_mesh_sampler.hpp>
#include <libfloor_rt/routing/destination_field.hpp>
#include <libfloor_rt/routing/grid_distance_field.hpp>
#include <libfloor_rt/routing/route_instructions.hpp>
#include <libfloor_rt/routing/router.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;
using namespace libfloor;

double secondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }
double uniform(std::mt19937_64& random) { return static_cast<double>(random() >> 11) * 0x1.0p-53; }

double percentile(std::vector<double> values, double q) {
    if (values.empty()) return 0.0;
    std::sort(values.begin(), values.end());
    return values[std::min(values.size() - 1, static_cast<std::size_t>(q * static_cast<double>(values.size() - 1) + 0.5))];
}

void measureQueries(const rt::Router& router, const rt::MapBundle& bundle, rt::RouteProfile profile, int count) {
    const rt::NavMeshSampler sampler(router.map().mesh);
    std::mt19937_64 random(11);
    std::vector<double> milliseconds, crossFloor;
    std::size_t ok = 0, instructions = 0, byStairs = 0, byElevator = 0;
    double length = 0.0;
    for (int i = 0; i < count; ++i) {
        const rt::NavLocation a = sampler.sample(uniform(random), uniform(random), uniform(random));
        const rt::NavLocation b = sampler.sample(uniform(random), uniform(random), uniform(random));
        rt::RouteQuery q;
        q.from = {a.position.x, a.position.y, router.map().mesh.triangles[a.triangle].floor, a.position.z};
        q.to = {b.position.x, b.position.y, router.map().mesh.triangles[b.triangle].floor, b.position.z};
        q.profile = profile;
        const auto t0 = Clock::now();
        const rt::RouteResult r = router.route(q);
        const double ms = secondsSince(t0) * 1e3;
        milliseconds.push_back(ms);
        if (q.from.floor != q.to.floor) crossFloor.push_back(ms);
        if (r.ok()) {
            ++ok;
            length += r.length;
            instructions += rt::describeRoute(router, r, bundle.places()).size();
            bool stairs = false, elevator = false;
            for (const rt::RoutePoint& p : r.points) {
                stairs = stairs || p.move == rt::RouteMove::Stairs;
                elevator = elevator || p.move == rt::RouteMove::Elevator;
            }
            byStairs += stairs ? 1 : 0;
            byElevator += elevator ? 1 : 0;
        }
    }
    double mean = 0.0;
    for (double ms : milliseconds) mean += ms;
    mean /= static_cast<double>(std::max<std::size_t>(1, milliseconds.size()));
    std::printf("  %-16s %d random queries: mean %.2f ms, median %.2f ms, p95 %.2f ms, max %.2f ms; "
                "%zu across floors (median %.2f ms); %zu found (%zu by stairs, %zu by elevator), mean length %.1f m, %.1f instructions\n",
                std::string(rt::toString(profile)).c_str(), count, mean, percentile(milliseconds, 0.5), percentile(milliseconds, 0.95),
                percentile(milliseconds, 1.0), crossFloor.size(), percentile(crossFloor, 0.5), ok, byStairs, byElevator, ok ? length / static_cast<double>(ok) : 0.0,
                ok ? static_cast<double>(instructions) / static_cast<double>(ok) : 0.0);
}

void measureField(const rt::Router& router) {
    const rt::NavMeshSampler sampler(router.map().mesh);
    std::mt19937_64 random(5);
    double computeSeconds = 0.0;
    const int destinations = 3;
    std::vector<rt::NavLocation> particles;
    for (int i = 0; i < 10000; ++i) particles.push_back(sampler.sample(uniform(random), uniform(random), uniform(random)));
    double readNs = 0.0, checksum = 0.0;
    std::size_t reachable = 0;
    for (int d = 0; d < destinations; ++d) {
        const rt::NavLocation at = sampler.sample(uniform(random), uniform(random), uniform(random));
        rt::RouteQuery q;
        q.to = {at.position.x, at.position.y, router.map().mesh.triangles[at.triangle].floor, at.position.z};
        auto t0 = Clock::now();
        const rt::DestinationField field = rt::DestinationField::compute(router, q);
        computeSeconds += secondsSince(t0);
        t0 = Clock::now();
        for (const rt::NavLocation& p : particles) {
            const double v = field.distanceAt(p);
            if (std::isfinite(v)) {
                checksum += v;
                ++reachable;
            }
        }
        readNs += secondsSince(t0) * 1e9 / static_cast<double>(particles.size());
    }
    std::printf("  destination field: %.1f ms per destination (%zu vertices); distanceAt %.0f ns per particle "
                "(%zu of %zu reachable, checksum %.0f)\n",
                computeSeconds * 1e3 / destinations, router.map().mesh.vertices.size(), readNs / destinations, reachable,
                particles.size() * destinations, checksum);
}

void measure(const std::string& name, const Building& building) {
    MapBuildOptions options;
    options.includeGrid = false;
    auto t0 = Clock::now();
    const MapBuildResult built = buildMapBundle(building, options);
    if (!built.ok) {
        std::printf("%s: the bundle build failed (%zu diagnostics)\n", name.c_str(), built.diagnostics.size());
        return;
    }
    std::vector<std::uint64_t> storage((built.bundle.size() + 7) / 8);
    std::memcpy(storage.data(), built.bundle.data(), built.bundle.size());
    rt::MapBundle bundle;
    if (bundle.open({reinterpret_cast<const std::byte*>(storage.data()), built.bundle.size()}) != rt::Status::Ok) {
        std::printf("%s: the bundle does not open: %s\n", name.c_str(), bundle.detail().c_str());
        return;
    }
    const double buildSeconds = secondsSince(t0);
    t0 = Clock::now();
    const rt::Router router = rt::Router::fromBundle(bundle);
    std::printf("%s: %zu floors, %zu triangles, %zu elevator stops (bundle %.1f s); router set up in %.1f ms\n", name.c_str(),
                bundle.metadata().floors.size(), bundle.navMesh().triangles.size(), bundle.navMesh().elevatorStops.size(), buildSeconds,
                secondsSince(t0) * 1e3);
    for (rt::RouteProfile profile : {rt::RouteProfile::Default, rt::RouteProfile::StepFree, rt::RouteProfile::AvoidEscalators})
        measureQueries(router, bundle, profile, 200);
    measureField(router);

    const WalkableSurface surface = computeWalkableSurface(building);
    const NavGrid grid = buildNavGrid(building, surface);
    if (grid.empty()) return;
    const rt::NavGridView view = grid.view();
    const rt::NavPoint destination = view.position(static_cast<std::uint32_t>(view.vertices.size() / 2));
    t0 = Clock::now();
    const rt::GridDistanceField field = rt::computeGridDistanceField(view, destination);
    const double gridSeconds = secondsSince(t0);
    std::size_t reached = 0;
    for (float d : field.distance) reached += std::isfinite(d) ? 1 : 0;
    std::printf("  grid Dijkstra (3.31) at gs %.2f m: %.1f ms over %zu vertices (%zu reached)\n", view.spacing(), gridSeconds * 1e3,
                view.vertices.size(), reached);
}

}  // namespace

int main(int argc, char** argv) {
    measure("generated 5 floors 100x100 m", generateBuilding(GeneratorOptions{}));
    for (const char* sample : {"office", "museum"}) {
        const LoadResult loaded = loadFloorplan(std::string(FLOOR_SOURCE_DIR) + "/samples/" + sample + "/" + sample + ".floorplan.json");
        if (loaded.building) measure(sample, *loaded.building);
    }
    for (int i = 1; i < argc; ++i) {
        const LoadResult loaded = loadFloorplan(argv[i]);
        if (loaded.building) measure(argv[i], *loaded.building);
    }
    return 0;
}
