// SPDX-License-Identifier: Apache-2.0
// The phone's RSSI offset: the scalar Kalman estimator on hand-made residuals, and the Wi-Fi
// residual rows it reads (the offset taken out of the readings, the mean over predicted APs,
// the likelihood with a level shared by a scan's residuals).
#include <libfloor_rt/localizer/rssi_offset.hpp>
#include <libfloor_rt/localizer/wifi_residuals.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <span>
#include <cmath>
#include <limits>
#include <vector>

namespace libfloor::rt {
namespace {

TEST(RssiOffsetEstimator, ConvergesOnAConsistentResidualFromATightCloud) {
    RssiOffsetEstimator estimator;
    const double trueOffset = 6.0;
    // A tight cloud: every particle sees the part of the offset not yet taken out.
    for (int scan = 0; scan < 40; ++scan) {
        const double residual = trueOffset - estimator.offsetDb();
        const std::vector<double> residuals(10, residual), weights(10, 0.1);
        ASSERT_TRUE(estimator.update(residuals, weights, 25, 10.0));
    }
    EXPECT_NEAR(estimator.offsetDb(), trueOffset, 0.5);
    EXPECT_LT(estimator.sigmaDb(), 1.5);
    EXPECT_EQ(estimator.scans(), 40u);
}

TEST(RssiOffsetEstimator, ASpreadCloudMovesItLessThanATightOne) {
    RssiOffsetEstimator tight, spread;
    // Same weighted mean residual (+6 dB); the spread cloud's particles disagree by ±8 dB.
    tight.update(std::vector<double>{6.0, 6.0}, std::vector<double>{0.5, 0.5}, 25, 10.0);
    spread.update(std::vector<double>{-2.0, 14.0}, std::vector<double>{0.5, 0.5}, 25, 10.0);
    EXPECT_GT(tight.offsetDb(), 0.0);
    EXPECT_GT(spread.offsetDb(), 0.0);
    EXPECT_LT(spread.offsetDb(), 0.6 * tight.offsetDb());
    EXPECT_GT(spread.sigmaDb(), tight.sigmaDb());
}

TEST(RssiOffsetEstimator, LeavesOutUnweightedAndUndefinedParticlesAndStaysWithinItsClamp) {
    RssiOffsetEstimator estimator;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    EXPECT_FALSE(estimator.update(std::vector<double>{nan, 3.0}, std::vector<double>{1.0, 0.0}, 10, 10.0));
    EXPECT_FALSE(estimator.update(std::vector<double>{}, std::vector<double>{}, 10, 10.0));
    EXPECT_FALSE(estimator.update(std::vector<double>{3.0}, std::vector<double>{1.0}, 0, 10.0));
    EXPECT_EQ(estimator.offsetDb(), 0.0);
    EXPECT_EQ(estimator.scans(), 0u);
    // The NaN particle is ignored, the other one counts.
    EXPECT_TRUE(estimator.update(std::vector<double>{nan, 3.0}, std::vector<double>{0.5, 0.5}, 10, 10.0));
    EXPECT_GT(estimator.offsetDb(), 0.0);
    for (int i = 0; i < 200; ++i) estimator.update(std::vector<double>{80.0}, std::vector<double>{1.0}, 50, 10.0);
    EXPECT_DOUBLE_EQ(estimator.offsetDb(), RssiOffsetConfig{}.maxOffsetDb);
}

// One point storing APs 0 and 1 (not 2): predictions −50 and −60 dBm, threshold −100.
struct OnePoint {
    std::vector<std::uint32_t> start{0, 2};
    std::vector<std::uint16_t> ap{0, 1};
    std::vector<std::int8_t> rssi{-50, -60};
    WifiPredictionView view;
    WifiObservation scan;
    OnePoint() {
        view.threshold = -100;
        view.pointCount = 1;
        view.accessPointCount = 3;
        view.pointStart = start;
        view.accessPoint = ap;
        view.rssi = rssi;
        scan.readings = {{0, -44.0, 1}, {1, -56.0, 1}, {2, -90.0, 1}};
    }
    WifiResiduals rows(const WifiLikelihoodModel& model, double offsetDb, double minPredictedDbm = -1000.0) const {
        WifiResiduals r;
        r.begin(view, scan, model, {offsetDb, minPredictedDbm});
        r.markPoint(0);
        r.fillRow(0);
        return r;
    }
};

// The residual rows bit for bit as the merge of a point's stored values with the scan's APs
// makes them (WifiResiduals fills them in one pass over the stored values, and sums the unheard
// costs in four partial sums where every order is exact): on random points, scans and models.
struct MergedRow {
    std::vector<float> residual;
    float unheard = 0.0f;
    float storedSum = 0.0f;
    float storedCount = 0.0f;
};

MergedRow mergedRow(const WifiPredictionView& view, std::uint32_t p, const WifiObservation& scan, const WifiLikelihoodModel& model,
                    const ScanLevel& level) {
    std::vector<std::uint32_t> aps;
    std::vector<float> measured;
    for (const ApReading& r : scan.readings) {
        if (r.apIndex >= view.accessPointCount) continue;
        aps.push_back(r.apIndex);
        measured.push_back(static_cast<float>(r.rssi - level.offsetDb));
    }
    const bool unheardOn = model.unheardDbm > static_cast<double>(view.threshold);
    const double scale = 0.5 / (model.sigmaDb * model.sigmaDb);
    const double cap = model.outlierCap > 0.0 ? model.outlierCap : std::numeric_limits<double>::infinity();
    const auto cost = [&](std::int8_t v) {
        const double excess = static_cast<double>(v) - model.unheardDbm;
        return excess > 0.0 ? static_cast<float>(std::min(excess * excess * scale, cap)) : 0.0f;
    };
    MergedRow out;
    out.residual.resize(aps.size());
    double unheard = 0.0, storedSum = 0.0;
    int storedCount = 0;
    std::uint32_t k = view.pointStart[p];
    const std::uint32_t end = view.pointStart[p + 1];
    for (std::size_t a = 0; a < aps.size(); ++a) {
        while (k < end && view.accessPoint[k] < aps[a]) {
            if (unheardOn) unheard += static_cast<double>(cost(view.rssi[k]));
            ++k;
        }
        const bool stored = k < end && view.accessPoint[k] == aps[a];
        const double predicted = stored ? view.rssi[k] : view.absentAt(p);
        if (stored) ++k;
        out.residual[a] = measured[a] - static_cast<float>(predicted);
        if (stored && predicted >= level.minPredictedDbm) {
            storedSum += static_cast<double>(out.residual[a]);
            ++storedCount;
        }
    }
    for (; unheardOn && k < end; ++k) unheard += static_cast<double>(cost(view.rssi[k]));
    out.unheard = unheardOn ? static_cast<float>(unheard) : 0.0f;
    out.storedSum = static_cast<float>(storedSum);
    out.storedCount = static_cast<float>(storedCount);
    return out;
}

TEST(WifiResiduals, RowsAreTheMergeOfStoredValuesAndScanBitForBit) {
    std::uint64_t state = 12345;
    const auto next = [&] {
        std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    };
    const auto uniform = [&] { return static_cast<double>(next() >> 11) * (1.0 / 9007199254740992.0); };
    constexpr std::uint32_t kPoints = 400, kAps = 150;
    std::vector<std::uint32_t> start{0};
    std::vector<std::uint16_t> ap;
    std::vector<std::int8_t> rssi, absent;
    for (std::uint32_t p = 0; p < kPoints; ++p) {
        const double share = uniform();  // from almost nothing stored to almost everything
        int weakest = -20;
        for (std::uint32_t a = 0; a < kAps; ++a) {
            if (uniform() >= share) continue;
            const int v = -100 + static_cast<int>(uniform() * 80.0);
            ap.push_back(static_cast<std::uint16_t>(a));
            rssi.push_back(static_cast<std::int8_t>(v));
            weakest = std::min(weakest, v);
        }
        start.push_back(static_cast<std::uint32_t>(rssi.size()));
        absent.push_back(static_cast<std::int8_t>(-100 + static_cast<int>(uniform() * (weakest + 100))));
    }
    WifiPredictionView view;
    view.threshold = -100;
    view.pointCount = kPoints;
    view.accessPointCount = kAps;
    view.pointStart = start;
    view.accessPoint = ap;
    view.rssi = rssi;
    view.absent = absent;

    const std::vector<WifiLikelihoodModel> models = {
        {10.0, 0.0, 0.0, -70.0, 0.0},      // the defaults: unheard costs, summed exactly in any order
        {7.3, 4.0, 8.0, -72.37, 0.0},      // capped, a non-integer unheard level
        {10.0, 0.0, 0.0, -70.0000001, 4.0},  // costs down to 1e-14: partial sums no longer exact
        {10.0, 0.0, 0.0, -200.0, 9.0},     // no unheard term
    };
    const std::vector<ScanLevel> levels = {{0.0, -1000.0}, {3.7, -80.5}, {-2.25, -60.0}};
    int compared = 0;
    for (int s = 0; s < 12; ++s) {
        WifiObservation scan;
        for (std::uint32_t a = 0; a < kAps + 3; ++a)  // a few APs beyond the predictions
            if (uniform() < 0.25) scan.readings.push_back({a, -95.0 + 65.0 * uniform(), 1});
        if (s == 11 && scan.readings.size() > 2) scan.readings.insert(scan.readings.begin() + 2, scan.readings[1]);  // a repeated AP
        for (const WifiLikelihoodModel& model : models) {
            for (const ScanLevel& level : levels) {
                WifiResiduals rows;
                rows.begin(view, scan, model, level);
                for (std::uint32_t p = 0; p < kPoints; ++p) rows.markPoint(p);
                for (std::size_t i = 0; i < rows.markedCount(); ++i) rows.fillRow(i);
                std::vector<float> scratch(rows.rowSize());
                for (std::uint32_t p = 0; p < kPoints; ++p) {
                    const MergedRow expected = mergedRow(view, p, scan, model, level);
                    const std::span<const float> row = rows.row(p);
                    ASSERT_EQ(row.size(), expected.residual.size());
                    for (std::size_t a = 0; a < row.size(); ++a)
                        ASSERT_EQ(std::bit_cast<std::uint32_t>(row[a]), std::bit_cast<std::uint32_t>(expected.residual[a]))
                            << "scan " << s << ", point " << p << ", AP slot " << a;
                    ASSERT_EQ(std::bit_cast<std::uint32_t>(rows.unheardPenalty(p)), std::bit_cast<std::uint32_t>(expected.unheard))
                        << "scan " << s << ", point " << p;
                    const double mean = rows.meanPredictedResidual(p);
                    const double expectedMean = expected.storedCount > 0.0f ? expected.storedSum / expected.storedCount
                                                                            : std::numeric_limits<double>::quiet_NaN();
                    ASSERT_EQ(std::isnan(mean), std::isnan(expectedMean));
                    if (!std::isnan(mean)) ASSERT_EQ(std::bit_cast<std::uint64_t>(mean), std::bit_cast<std::uint64_t>(expectedMean));
                    double squared = 0.0;
                    const double kept = rows.logLikelihood(p, model, squared);
                    ASSERT_EQ(std::bit_cast<std::uint64_t>(rows.pointLogLikelihood(p, model, scratch)), std::bit_cast<std::uint64_t>(kept));
                    ++compared;
                }
            }
        }
    }
    EXPECT_EQ(compared, 12 * 4 * 3 * static_cast<int>(kPoints));
}

TEST(WifiResiduals, TakesTheOffsetOutAndAveragesOverThePredictedAccessPointsOnly) {
    const OnePoint p;
    const WifiResiduals plain = p.rows({}, 0.0);
    EXPECT_FLOAT_EQ(plain.row(0)[0], 6.0f);
    EXPECT_FLOAT_EQ(plain.row(0)[1], 4.0f);
    EXPECT_FLOAT_EQ(plain.row(0)[2], 10.0f);  // against the threshold
    EXPECT_DOUBLE_EQ(plain.meanPredictedResidual(0), 5.0);  // AP 2 is not predicted there
    const WifiResiduals shifted = p.rows({}, 5.0);
    EXPECT_FLOAT_EQ(shifted.row(0)[0], 1.0f);
    EXPECT_DOUBLE_EQ(shifted.meanPredictedResidual(0), 0.0);
    const std::uint32_t corners[3] = {0, 0, 0};
    const float b[3] = {0.2f, 0.3f, 0.5f};
    EXPECT_NEAR(plain.meanPredictedResidual(corners, b), 5.0, 1e-6);
    // Only APs predicted at least −55 dBm: AP 0.
    EXPECT_DOUBLE_EQ(p.rows({}, 0.0, -55.0).meanPredictedResidual(0), 6.0);
    EXPECT_TRUE(std::isnan(p.rows({}, 0.0, -45.0).meanPredictedResidual(0)));
}

TEST(WifiResiduals, NoPredictedAccessPointGivesNoMeanResidual) {
    OnePoint p;
    p.scan.readings = {{2, -90.0, 1}};
    EXPECT_TRUE(std::isnan(p.rows({}, 0.0).meanPredictedResidual(0)));
}

// −½ rᵀ (σ²I + c·11ᵀ)⁻¹ r, by solving the 3×3 system directly.
double gaussianExponent(const std::array<double, 3>& r, double sigma, double c) {
    std::array<std::array<double, 4>, 3> m{};
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) m[i][j] = c + (i == j ? sigma * sigma : 0.0);
        m[i][3] = r[i];
    }
    for (int k = 0; k < 3; ++k)
        for (int i = k + 1; i < 3; ++i) {
            const double f = m[i][k] / m[k][k];
            for (int j = k; j < 4; ++j) m[i][j] -= f * m[k][j];
        }
    std::array<double, 3> x{};
    for (int i = 2; i >= 0; --i) {
        double s = m[i][3];
        for (int j = i + 1; j < 3; ++j) s -= m[i][j] * x[j];
        x[i] = s / m[i][i];
    }
    return -0.5 * (r[0] * x[0] + r[1] * x[1] + r[2] * x[2]);
}

TEST(WifiResiduals, ASharedLevelGivesTheGaussianWithThatCommonVariance) {
    const OnePoint p;
    WifiLikelihoodModel model;
    model.sigmaDb = 10.0;
    model.commonModeVarianceDb2 = 25.0;
    const WifiResiduals r = p.rows(model, 0.0);
    double squared = 0.0;
    EXPECT_NEAR(r.logLikelihood(0, model, squared), gaussianExponent({6.0, 4.0, 10.0}, 10.0, 25.0), 1e-9);
    EXPECT_NEAR(squared, 36.0 + 16.0 + 100.0, 1e-9);
    model.commonModeVarianceDb2 = 0.0;
    EXPECT_NEAR(r.logLikelihood(0, model, squared), gaussianExponent({6.0, 4.0, 10.0}, 10.0, 0.0), 1e-9);
}

TEST(WifiResiduals, ASharedLevelCostsLessThanTheSamePatternOfIndependentErrors) {
    OnePoint level, pattern;
    level.scan.readings = {{0, -42.0, 1}, {1, -52.0, 1}};    // both +8 dB
    pattern.scan.readings = {{0, -42.0, 1}, {1, -68.0, 1}};  // +8 and −8 dB: same Σr²
    WifiLikelihoodModel model;
    model.commonModeVarianceDb2 = 36.0;
    double squared = 0.0;
    const double levelLl = level.rows(model, 0.0).logLikelihood(0, model, squared);
    const double patternLl = pattern.rows(model, 0.0).logLikelihood(0, model, squared);
    EXPECT_GT(levelLl, patternLl);
    model.commonModeVarianceDb2 = 0.0;
    EXPECT_DOUBLE_EQ(level.rows(model, 0.0).logLikelihood(0, model, squared),
                     pattern.rows(model, 0.0).logLikelihood(0, model, squared));
}

}  // namespace
}  // namespace libfloor::rt
