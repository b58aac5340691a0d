// SPDX-License-Identifier: GPL-3.0-or-later
#include "synthetic_survey.hpp"

#include <libfloor/wifi/heatmap_svg.hpp>
#include <libfloor/wifi/interpolation_error.hpp>
#include <libfloor/wifi/precomputed_predictions.hpp>
#include <libfloor/work_progress.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <stop_token>
#include <vector>

namespace libfloor {
namespace {

std::vector<AccessPointModel> someModels(const WifiEnvironment& env, std::size_t floors) {
    std::vector<AccessPointModel> models;
    for (int i = 0; i < 4; ++i) {
        AccessPointModel m;
        m.accessPointId = "ap-" + std::to_string(i);
        m.kind = WifiModelKind::Ldcw;
        m.traits = traitsOf(m.kind);
        m.everywhere = empiricParams({3.0 + 8 * i, 5.0 + 3 * i, 2.5});
        m.perFloor.resize(floors);
        if (i == 3) {  // regional: only floor 1 has a set
            m.kind = WifiModelKind::LdcPerFloor;
            m.traits = traitsOf(m.kind);
            m.perFloor[1] = m.everywhere;
            m.everywhere.reset();
        }
        models.push_back(m);
    }
    (void)env;
    return models;
}

TEST(PrecomputedPredictions, ParallelPredictionsMatchSerialOnes) {
    const Building b = testing::makeLayout({.floors = 2, .width = 30, .depth = 20, .wallsAcross = 3, .wallsAlong = 2});
    const WifiEnvironment env(b);
    const auto models = someModels(env, 2);
    std::vector<PredictionPoint> points;
    for (int i = 0; i < 3000; ++i) {
        const std::size_t f = static_cast<std::size_t>(i % 2);
        points.push_back({f, env.toAbsolute(f, {0.01 * i, 0.006 * i, 1.2})});
    }
    const std::vector<double> all = predictAtPoints(env, models, points);
    ASSERT_EQ(all.size(), points.size() * models.size());
    for (std::size_t p = 0; p < points.size(); p += 37) {
        for (std::size_t m = 0; m < models.size(); ++m) {
            const auto expected = predictRssi(env, models[m], points[p].floor, points[p].position);
            if (expected) EXPECT_EQ(all[p * models.size() + m], *expected);
            else EXPECT_TRUE(std::isnan(all[p * models.size() + m]));
        }
    }
    // No dependence on scheduling: bit-identical (NaN where no set applies).
    const std::vector<double> again = predictAtPoints(env, models, points);
    ASSERT_EQ(again.size(), all.size());
    EXPECT_EQ(std::memcmp(again.data(), all.data(), all.size() * sizeof(double)), 0);
}

// A stop thrown from the workers reaches the caller as WorkCancelled, and nothing else escapes.
TEST(PrecomputedPredictions, AStopEndsThePredictionsWithWorkCancelled) {
    const Building b = testing::makeLayout({.floors = 2, .width = 30, .depth = 20, .wallsAcross = 3, .wallsAlong = 2});
    const WifiEnvironment env(b);
    const auto models = someModels(env, 2);
    std::vector<PredictionPoint> points;
    for (int i = 0; i < 3000; ++i) points.push_back({0, env.toAbsolute(0, {0.01 * i, 0.006 * i, 1.2})});
    std::stop_source stop;
    stop.request_stop();
    EXPECT_THROW(predictAtPoints(env, models, points, WorkProgress({}, stop.get_token())), WorkCancelled);
}

// A 2 m grid of vertices on both floors, two triangles per cell; `collapsed` puts all three
// corners of every triangle on its first vertex.
struct GridMesh {
    std::vector<PredictionPoint> vertices;
    std::vector<InterpolationTriangle> triangles;
};

GridMesh gridMesh(const WifiEnvironment& env, bool collapsed) {
    constexpr std::uint32_t kColumns = 16;
    constexpr std::uint32_t kRows = 11;
    GridMesh mesh;
    for (std::size_t f = 0; f < 2; ++f) {
        const auto first = static_cast<std::uint32_t>(mesh.vertices.size());
        for (std::uint32_t k = 0; k < kRows; ++k)
            for (std::uint32_t i = 0; i < kColumns; ++i) mesh.vertices.push_back({f, env.toAbsolute(f, {2.0 * i, 2.0 * k, 1.2})});
        for (std::uint32_t k = 0; k + 1 < kRows; ++k) {
            for (std::uint32_t i = 0; i + 1 < kColumns; ++i) {
                const std::uint32_t a = first + k * kColumns + i;
                if (collapsed) {
                    mesh.triangles.push_back({{a, a, a}, f});
                    mesh.triangles.push_back({{a + 1, a + 1, a + 1}, f});
                } else {
                    mesh.triangles.push_back({{a, a + 1, a + kColumns}, f});
                    mesh.triangles.push_back({{a + 1, a + kColumns + 1, a + kColumns}, f});
                }
            }
        }
    }
    return mesh;
}

// 600 triangles in pieces of 16 on the workers (the loop TSan checks in the tsan preset).
TEST(InterpolationError, EveryTriangleIsSampledAndTheStatisticsDoNotDependOnScheduling) {
    const Building b = testing::makeLayout({.floors = 2, .width = 30, .depth = 20, .wallsAcross = 3, .wallsAlong = 2});
    const WifiEnvironment env(b);
    const auto models = someModels(env, 2);
    const GridMesh mesh = gridMesh(env, false);
    ASSERT_EQ(mesh.triangles.size(), 600u);
    const std::vector<double> atVertices = predictAtPoints(env, models, mesh.vertices);
    const InterpolationErrorOptions options{.samplesPerTriangle = 4, .seed = 3, .minRssi = -1e9};
    const InterpolationErrorStats stats = measureInterpolationError(env, models, mesh.vertices, atVertices, mesh.triangles, options);
    // Floor 0: the three models set everywhere; floor 1: those and the regional one.
    EXPECT_EQ(stats.samples, 300u * 4u * 3u + 300u * 4u * 4u);
    EXPECT_LE(stats.median, stats.p95);
    EXPECT_LE(stats.p95, stats.max);
    EXPECT_GT(stats.max, 0.0);
    const InterpolationErrorStats again = measureInterpolationError(env, models, mesh.vertices, atVertices, mesh.triangles, options);
    EXPECT_EQ(std::memcmp(&again.mean, &stats.mean, sizeof(double)), 0);
    EXPECT_EQ(std::memcmp(&again.median, &stats.median, sizeof(double)), 0);
    EXPECT_EQ(std::memcmp(&again.p95, &stats.p95, sizeof(double)), 0);
    EXPECT_EQ(std::memcmp(&again.max, &stats.max, sizeof(double)), 0);
}

// A triangle shrunk to a vertex interpolates to that vertex's own prediction: no error but rounding.
TEST(InterpolationError, ATriangleShrunkToAVertexHasNoError) {
    const Building b = testing::makeLayout({.floors = 2, .width = 30, .depth = 20, .wallsAcross = 3, .wallsAlong = 2});
    const WifiEnvironment env(b);
    const auto models = someModels(env, 2);
    const GridMesh mesh = gridMesh(env, true);
    const std::vector<double> atVertices = predictAtPoints(env, models, mesh.vertices);
    const InterpolationErrorStats stats =
        measureInterpolationError(env, models, mesh.vertices, atVertices, mesh.triangles, {.samplesPerTriangle = 2, .minRssi = -1e9});
    EXPECT_EQ(stats.samples, 300u * 2u * 3u + 300u * 2u * 4u);
    EXPECT_LT(stats.max, 1e-9);
}

TEST(PrecomputedPredictions, QuantizationStaysWithinItsBound) {
    std::vector<double> values;
    std::mt19937_64 rng(3);
    for (int i = 0; i < 5000; ++i) values.push_back(testing::uniform(rng, -120, -10));
    values.push_back(std::nan(""));
    values.push_back(-90.5);  // exactly the threshold minus a half: not stored
    values.push_back(-90.0);
    values.push_back(-89.5);
    const std::size_t points = values.size();
    const int threshold = -90;
    const QuantizedPredictions q = quantizePredictions(values, points, 1, threshold);
    const std::vector<double> back = dequantizePredictions(q);
    ASSERT_EQ(back.size(), values.size());
    std::size_t stored = 0;
    for (std::size_t i = 0; i < values.size(); ++i) {
        const double v = values[i];
        if (std::isnan(v) || v < threshold) {
            EXPECT_EQ(back[i], threshold);
        } else {
            ++stored;
            EXPECT_LE(std::abs(back[i] - v), 0.5) << v;
        }
        if (!std::isnan(v) && v >= threshold - 0.5) {
            EXPECT_LE(std::abs(back[i] - v), 0.5) << v;
        }
    }
    EXPECT_EQ(q.rssi.size(), stored);
    EXPECT_GT(values.size() - stored, 1000u);  // the weak values really are not stored
    EXPECT_THROW(quantizePredictions(values, points, 1, -200), std::invalid_argument);
    EXPECT_THROW(quantizePredictions(values, points + 1, 1, -90), std::invalid_argument);
}

TEST(Heatmaps, AreDeterministicSvgWithLegendAndWalls) {
    const Building b = testing::makeLayout({.floors = 2, .width = 30, .depth = 20, .wallsAcross = 3, .wallsAlong = 2});
    const WifiEnvironment env(b);
    const auto models = someModels(env, 2);
    const std::string svg = heatmapSvg(b, env, models[0], 0);
    EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
    EXPECT_NE(svg.find("</svg>"), std::string::npos);
    EXPECT_NE(svg.find("-100 dBm"), std::string::npos);  // legend
    EXPECT_NE(svg.find("<line"), std::string::npos);     // walls
    EXPECT_EQ(std::count(svg.begin(), svg.end(), '\n') > 600, true);  // 30 × 20 cells
    EXPECT_EQ(heatmapSvg(b, env, models[0], 0), svg);
    // The regional model has no set on floor 0: no cells there, but a valid picture.
    const std::string empty = heatmapSvg(b, env, models[3], 0);
    EXPECT_EQ(empty.find("<rect x=\"26.00\""), std::string::npos);
    const std::string coverage = coverageSvg(b, env, models, 1);
    EXPECT_NE(coverage.find("Access points above -80 dBm"), std::string::npos);
    EXPECT_NE(coverage.find("strongest signal"), std::string::npos);
    EXPECT_EQ(coverageSvg(b, env, models, 1), coverage);
}

}  // namespace
}  // namespace libfloor
