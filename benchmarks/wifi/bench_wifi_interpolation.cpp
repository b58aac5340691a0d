// SPDX-License-Identifier: GPL-3.0-or-later
// The interpolation study (docs/wifi-models.md): on the office sample, with every model fitted
// to its 40 references, predictions are stored at the navigation-mesh vertices for
// maxEdgeLength 1, 2 and 4 m and interpolated barycentrically at random points inside the
// triangles; the table compares them with the model evaluated directly at those points.
// The set-up is shared with tests/libfloor/wifi/test_interpolation.cpp, which asserts limits.

#include "../../tests/libfloor/wifi/office_study.hpp"

#include <libfloor/wifi/precomputed_predictions.hpp>

#include <chrono>
#include <cstdio>

int main() {
    using namespace libfloor;
    using Clock = std::chrono::steady_clock;
    std::optional<Building> office = testing::loadOfficeSample();
    if (!office) {
        std::printf("cannot read samples/office/office.floorplan.json\n");
        return 1;
    }
    const WifiEnvironment environment(*office);
    std::printf("office sample: %zu access points, phone height 1.2 m, 4 random points per triangle, pairs with "
                "both values below -100 dBm left out\n\n",
                office->accessPoints.size());
    std::printf("%-13s %6s %8s %9s %9s %8s %8s %8s %8s %10s\n", "model", "edge m", "vertices", "triangles", "pairs",
                "mean dB", "median", "p95", "max", "precompute");
    for (WifiModelKind kind : {WifiModelKind::Ld, WifiModelKind::Ldc, WifiModelKind::Ldcw, WifiModelKind::EmpiricLd}) {
        const std::vector<AccessPointModel> models = testing::fittedModels(*office, environment, kind);
        for (double edge : {1.0, 2.0, 4.0}) {
            const NavMesh mesh = buildNavMesh(*office, computeWalkableSurface(*office), {.maxEdgeLength = edge});
            const testing::MeshPoints points = testing::meshPoints(mesh, 1.2);
            const auto start = Clock::now();
            const std::vector<double> atVertices = predictAtPoints(environment, models, points.vertices);
            const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
            const InterpolationErrorStats s = measureInterpolationError(
                environment, models, points.vertices, atVertices, points.triangles, {.samplesPerTriangle = 4, .seed = 7});
            std::printf("%-13s %6.0f %8zu %9zu %9zu %8.3f %8.3f %8.3f %8.2f %8.1f ms\n",
                        std::string(toString(kind)).c_str(), edge, points.vertices.size(), points.triangles.size(),
                        s.samples, s.mean, s.median, s.p95, s.max, seconds * 1e3);
        }
    }
    return 0;
}
