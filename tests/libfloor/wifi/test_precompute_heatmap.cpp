// SPDX-License-Identifier: GPL-3.0-or-later
#include "synthetic_survey.hpp"

#include <libfloor/wifi/heatmap_svg.hpp>
#include <libfloor/wifi/precomputed_predictions.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <stdexcept>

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
