// SPDX-License-Identifier: GPL-3.0-or-later
// Predicting every access point at ~100k points of a large building with the wall model, with
// the per-floor wall grids and with a naive loop over all walls. Prints times and the speed-up,
// and checks that both count exactly the same walls.

#include <libfloor/generate/building_generator.hpp>
#include <libfloor/wifi/precomputed_predictions.hpp>
#include <libfloor/wifi/propagation_model.hpp>
#include <libfloor/wifi/wifi_environment.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace

int main(int argc, char** argv) {
    using namespace libfloor;
    const int targetPoints = argc > 1 ? std::atoi(argv[1]) : 100000;
    const int naiveStride = argc > 2 ? std::atoi(argv[2]) : 50;  // naive path on every n-th point
    WifiEnvironmentOptions environmentOptions;
    environmentOptions.gridCellSize = argc > 3 ? std::atof(argv[3]) : 0.0;  // 0: the automatic choice

    GeneratorOptions options;
    options.floors = 5;
    options.width = 100.0;
    options.depth = 100.0;
    options.accessPoints = 50;
    options.seed = 1;
    options.knownApPositions = true;
    auto start = Clock::now();
    const Building building = generateBuilding(options);
    const double generateSeconds = secondsSince(start);

    start = Clock::now();
    const WifiEnvironment environment(building, environmentOptions);
    const double prepareSeconds = secondsSince(start);

    std::vector<AccessPointModel> models;
    for (const AccessPoint& ap : building.accessPoints) {
        const auto floor = environment.floorIndex(ap.floor);
        if (!ap.position || !floor) continue;
        AccessPointModel model;
        model.accessPointId = ap.id;
        model.kind = WifiModelKind::Ldcw;
        model.traits = traitsOf(model.kind);
        model.everywhere = empiricParams(environment.toAbsolute(*floor, *ap.position));
        models.push_back(model);
    }

    // A regular grid of points inside each floor's area at phone height, spaced for the target.
    double area = 0.0;
    const Box3& box = environment.bounds();
    area = (box.max.x - box.min.x) * (box.max.y - box.min.y) * static_cast<double>(environment.floorCount());
    const double spacing = std::sqrt(area / targetPoints);
    std::vector<PredictionPoint> points;
    for (std::size_t f = 0; f < environment.floorCount(); ++f) {
        for (double y = box.min.y + spacing / 2; y < box.max.y; y += spacing) {
            for (double x = box.min.x + spacing / 2; x < box.max.x; x += spacing) {
                if (environment.floorArea(f).contains({x, y})) {
                    points.push_back({f, environment.toAbsolute(f, {x, y, 1.2})});
                }
            }
        }
    }

    std::printf("building: %zu floors, %zu walls, %zu access points; prepared in %.3f s (generated in %.3f s)\n",
                environment.floorCount(), environment.wallCount(), models.size(), prepareSeconds, generateSeconds);
    std::printf("points: %zu (spacing %.2f m), predictions: %zu\n", points.size(), spacing, points.size() * models.size());

    // Full run, accelerated and parallel: what the bundle precomputation does.
    start = Clock::now();
    const std::vector<double> all = predictAtPoints(environment, models, points);
    const double fullSeconds = secondsSince(start);
    std::printf("accelerated, parallel, all points:   %8.3f s  (%.2f us per prediction)\n", fullSeconds,
                1e6 * fullSeconds / static_cast<double>(all.size()));

    // Both paths serially on a subset, for a like-for-like speed-up and the identity check.
    std::vector<std::size_t> subset;
    for (std::size_t p = 0; p < points.size(); p += static_cast<std::size_t>(std::max(naiveStride, 1))) subset.push_back(p);
    long long crossingsFast = 0;
    long long crossingsNaive = 0;
    std::size_t mismatches = 0;
    std::vector<ObstacleCounts> fastCounts;
    fastCounts.reserve(subset.size() * models.size());
    start = Clock::now();
    for (std::size_t p : subset) {
        for (const AccessPointModel& m : models) {
            fastCounts.push_back(environment.countObstacles(m.everywhere->position, points[p].position));
        }
    }
    const double fastSeconds = secondsSince(start);
    start = Clock::now();
    std::size_t k = 0;
    for (std::size_t p : subset) {
        for (const AccessPointModel& m : models) {
            const ObstacleCounts naive = environment.countObstaclesNaive(m.everywhere->position, points[p].position);
            const ObstacleCounts& fast = fastCounts[k++];
            if (!(naive == fast)) ++mismatches;
            for (std::size_t c = 0; c < kObstacleClassCount; ++c) {
                crossingsFast += fast.walls[c];
                crossingsNaive += naive.walls[c];
            }
        }
    }
    const double naiveSeconds = secondsSince(start);
    const double scale = static_cast<double>(points.size()) / static_cast<double>(subset.size());
    std::printf("subset: every %d-th point = %zu points x %zu APs, one thread\n", naiveStride, subset.size(), models.size());
    std::printf("  grid (DDA) crossing counts:        %8.3f s  -> %8.2f s for all points\n", fastSeconds, fastSeconds * scale);
    std::printf("  naive loop over all walls:         %8.3f s  -> %8.2f s for all points\n", naiveSeconds, naiveSeconds * scale);
    std::printf("  speed-up of the grid:              %8.1f x\n", naiveSeconds / fastSeconds);
    std::printf("  all points, accelerated and parallel vs naive on one thread: %.2f s vs %.2f s, %.1f x\n",
                fullSeconds, naiveSeconds * scale, naiveSeconds * scale / fullSeconds);
    std::printf("  wall crossings counted: grid %lld, naive %lld, rays with different counts: %zu\n", crossingsFast,
                crossingsNaive, mismatches);
    if (mismatches != 0) {
        std::printf("ERROR: the accelerated and the naive crossing counts differ\n");
        return 1;
    }
    return 0;
}
