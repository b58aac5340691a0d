// SPDX-License-Identifier: GPL-3.0-or-later
// The survey correction (residual kriging) on synthetic surveys whose truth is known: a
// log-distance model plus a smooth field plus noise. Near the survey the corrected map follows
// the field, far from it the correction is 0 and σ the prior's; non-detections pull the map
// down; the closed-form cross-validation equals refitting without each walk; the same input
// gives the same bits.
#include "synthetic_survey.hpp"

#include <libfloor/wifi/residual_kriging.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <optional>
#include <random>

namespace libfloor {
namespace {

using testing::gaussian;

// The field the model misses: smooth, amplitude 6 dB (variance 9 dB² over a period).
double field(double x, double y) { return 6.0 * std::sin(x / 6.0) * std::cos(y / 5.0); }

struct Survey {
    Building building;
    std::vector<AccessPointModel> models;
    std::vector<std::size_t> readingsOf;
    ObservationSet observations;
};

AccessPointModel ldModel(const std::string& id, Vec3 position, double txPower, double exponent) {
    AccessPointModel m;
    m.accessPointId = id;
    m.kind = WifiModelKind::Ld;
    m.traits = traitsOf(WifiModelKind::Ld);
    PropagationParams p;
    p.position = position;
    p.txPower = txPower;
    p.exponent = exponent;
    m.everywhere = p;
    return m;
}

// Two floors of 200 × 40 m. Walks on floor 0 only, along y = 4, 8, ..., 36 from x = 0 to 40,
// a scan every metre; two access points near the surveyed end. Readings: model + field +
// N(0, noise²), whole dBm, left out below `sensitivity` (and where `shadowed` says).
template <typename Shadow>
Survey makeSurvey(double noise, double sensitivity, Shadow shadowed) {
    Survey s;
    s.building = testing::makeLayout({.floors = 2, .width = 200, .depth = 40});
    s.models = {ldModel("ap-a", {20, 20, 2.5}, -40, 2.0), ldModel("ap-b", {35, 10, 2.5}, -45, 2.2)};
    s.readingsOf = {0, 1};
    s.observations.readings.resize(2);
    const WifiEnvironment environment(s.building);
    std::mt19937_64 rng(11);
    for (int walk = 0; walk < 9; ++walk) {
        const double y = 4.0 + 4.0 * walk;
        for (int step = 0; step <= 40; ++step) {
            const Vec3 at{static_cast<double>(step), y, 1.2};
            const auto place = static_cast<std::uint32_t>(s.observations.places.size());
            s.observations.places.push_back({"walk-" + std::to_string(walk), 0, at});
            for (std::size_t m = 0; m < s.models.size(); ++m) {
                const double truth = *predictRssi(environment, s.models[m], 0, at) + field(at.x, at.y);
                const double rssi = std::round(truth + noise * gaussian(rng));
                if (rssi >= sensitivity && !shadowed(m, at)) s.observations.readings[m].push_back({place, rssi});
            }
        }
    }
    return s;
}

Survey plainSurvey() {
    return makeSurvey(2.0, -200.0, [](std::size_t, Vec3) { return false; });
}

std::vector<double> modelAt(const Survey& s, const std::vector<PredictionPoint>& points) {
    return predictAtPoints(WifiEnvironment(s.building), s.models, points);
}

TEST(ResidualKriging, RecoversASmoothFieldNearTheSurveyAndFallsBackFarFromIt) {
    const Survey s = plainSurvey();
    const WifiEnvironment environment(s.building);
    const std::optional<SurveyCorrection> correction =
        fitSurveyCorrection(environment, s.models, s.readingsOf, s.observations);
    ASSERT_TRUE(correction.has_value());
    const KrigingHyperparameters& hp = correction->kriging.parameters;
    std::printf("l %.2f m, signal %.2f dB^2, noise %.2f dB^2, CV %.2f dB (model alone %.2f dB)\n", hp.lengthScale,
                hp.signalVariance, hp.noiseVariance, correction->selection.crossValidatedRmse,
                correction->selection.uncorrectedRmse);
    EXPECT_EQ(correction->places, 9 * 41);
    EXPECT_EQ(correction->detected, 2 * 9 * 41);
    EXPECT_EQ(correction->censored, 0);
    // The noise is 2 dB (4 dB², plus 1/12 dB² of rounding). The field is smooth (analytic), so
    // a Matérn kernel with a long length scale and a large variance fits it best.
    EXPECT_GE(hp.lengthScale, 4.0);
    EXPECT_NEAR(hp.noiseVariance, 4.08, 1.5);
    // Held-out walks: about the noise with the correction; noise and field (2.9 dB RMS over
    // the survey) without.
    EXPECT_LT(correction->selection.crossValidatedRmse, 2.5);
    EXPECT_GT(correction->selection.uncorrectedRmse, 3.2);

    // Between the walks (2 m from the nearest), the corrected map follows model + field.
    std::vector<PredictionPoint> near;
    for (double x = 2.5; x <= 37.5; x += 5.0)
        for (double y = 6.0; y <= 34.0; y += 4.0) near.push_back({0, {x, y, 1.2}});
    std::vector<double> corrected = modelAt(s, near);
    const std::vector<double> model = corrected;
    const std::vector<double> sigma = applyResidualKriging(correction->kriging, near, corrected);
    double correctedSquared = 0.0;
    double modelSquared = 0.0;
    for (std::size_t p = 0; p < near.size(); ++p) {
        const double f = field(near[p].position.x, near[p].position.y);
        for (std::size_t m = 0; m < 2; ++m) {
            correctedSquared += std::pow(corrected[p * 2 + m] - (model[p * 2 + m] + f), 2);
            modelSquared += f * f;
        }
        EXPECT_LT(sigma[p], 0.8 * correction->kriging.priorSigma());
        EXPECT_GT(sigma[p], std::sqrt(hp.noiseVariance));
    }
    const double correctedRmse = std::sqrt(correctedSquared / (2.0 * near.size()));
    const double modelRmse = std::sqrt(modelSquared / (2.0 * near.size()));
    std::printf("between the walks: map error %.2f dB with the correction, %.2f dB without\n", correctedRmse, modelRmse);
    EXPECT_LT(correctedRmse, 0.8);
    EXPECT_GT(modelRmse, 2.5);

    // Beyond the cutoff, and on the floor without a survey: the model alone, σ the prior.
    const double far = 40.0 + correction->kriging.cutoffDistance + 1.0;
    ASSERT_LT(far, 200.0);
    const std::vector<PredictionPoint> away{{0, {far, 20, 1.2}}, {0, {199, 39, 1.2}}, {1, {20, 20, 4.2}}, {1, {10, 10, 4.2}}};
    std::vector<double> values = modelAt(s, away);
    const std::vector<double> untouched = values;
    const std::vector<double> awaySigma = applyResidualKriging(correction->kriging, away, values);
    EXPECT_EQ(values, untouched);
    for (double v : awaySigma) EXPECT_DOUBLE_EQ(v, correction->kriging.priorSigma());
}

TEST(ResidualKriging, SigmaGrowsFromTheNoiseNearTheSurveyToThePriorFarFromIt) {
    const Survey s = plainSurvey();
    const std::optional<SurveyCorrection> correction =
        fitSurveyCorrection(WifiEnvironment(s.building), s.models, s.readingsOf, s.observations);
    ASSERT_TRUE(correction.has_value());
    const KrigingHyperparameters& hp = correction->kriging.parameters;
    std::vector<PredictionPoint> line;
    for (double x = 40.0; x <= 40.0 + correction->kriging.cutoffDistance + 5.0; x += 1.0) line.push_back({0, {x, 20, 1.2}});
    std::vector<double> values = modelAt(s, line);
    const std::vector<double> sigma = applyResidualKriging(correction->kriging, line, values);
    // On a walk's end: the noise plus a little; then rising to the prior.
    EXPECT_LT(sigma.front(), std::sqrt(hp.noiseVariance + 0.25 * hp.signalVariance));
    for (std::size_t i = 1; i < sigma.size(); ++i) EXPECT_GE(sigma[i], sigma[i - 1] - 1e-9) << "at x " << line[i].position.x;
    EXPECT_NEAR(sigma.back(), correction->kriging.priorSigma(), 1e-12);
    EXPECT_GT(sigma.back() - sigma.front(), 1.0);
}

// ap-a is not heard in the survey's east part (x > 25), where its model predicts −70 dBm or
// more: the censored pseudo-readings at the detection level pull the map down there (ρ = 1);
// without them the map keeps the model's value; with ρ chosen by the cross-validation it lies
// in between.
TEST(ResidualKriging, NonDetectionsPullThePredictionsDown) {
    const Survey s = makeSurvey(2.0, -200.0, [](std::size_t m, Vec3 at) { return m == 0 && at.x > 25.0; });
    const WifiEnvironment environment(s.building);
    const std::optional<SurveyCorrection> censored = fitSurveyCorrection(environment, s.models, s.readingsOf, s.observations);
    ResidualKrigingOptions weighing;
    weighing.weighNonDetections = true;
    const std::optional<SurveyCorrection> weighed =
        fitSurveyCorrection(environment, s.models, s.readingsOf, s.observations, weighing);
    ResidualKrigingOptions ignoring;
    ignoring.censoredNonDetections = false;
    const std::optional<SurveyCorrection> ignored =
        fitSurveyCorrection(environment, s.models, s.readingsOf, s.observations, ignoring);
    ASSERT_TRUE(censored && ignored && weighed);
    EXPECT_EQ(censored->censored, 9 * 15);  // x = 26 .. 40 on 9 walks
    EXPECT_EQ(ignored->censored, 0);
    EXPECT_EQ(censored->kriging.parameters.nonDetectionWeight, 1.0);
    EXPECT_EQ(ignored->kriging.parameters.nonDetectionWeight, 0.0);
    const double rho = weighed->kriging.parameters.nonDetectionWeight;
    std::printf("non-detections' weight chosen by the cross-validation: %.2f\n", rho);
    EXPECT_GE(rho, 0.0);
    EXPECT_LE(rho, 1.0);
    const std::vector<PredictionPoint> east{{0, {33.5, 14, 1.2}}, {0, {37.5, 26, 1.2}}};
    std::vector<double> withCensoring = modelAt(s, east);
    const std::vector<double> model = withCensoring;
    std::vector<double> withoutCensoring = model;
    std::vector<double> weighedCensoring = model;
    applyResidualKriging(censored->kriging, east, withCensoring);
    applyResidualKriging(ignored->kriging, east, withoutCensoring);
    applyResidualKriging(weighed->kriging, east, weighedCensoring);
    for (std::size_t p = 0; p < east.size(); ++p) {
        SCOPED_TRACE(p);
        const double level = ResidualKrigingOptions{}.detectionLevel;
        EXPECT_GT(model[p * 2], -75.0);
        EXPECT_LT(withCensoring[p * 2], model[p * 2] - 12.0);  // pulled most of the way to the level
        EXPECT_GT(withCensoring[p * 2], level - 6.0);          // but not far below it
        EXPECT_LT(std::abs(withoutCensoring[p * 2] - model[p * 2] - field(east[p].position.x, east[p].position.y)), 10.0);
        EXPECT_GT(withoutCensoring[p * 2], model[p * 2] - 10.0);
        EXPECT_LE(weighedCensoring[p * 2], withoutCensoring[p * 2] + 1.0);
        EXPECT_GE(weighedCensoring[p * 2], withCensoring[p * 2] - 1.0);
    }
}

// The closed form (Q_GG)⁻¹ α_G against refitting without each walk and predicting its places.
TEST(ResidualKriging, CrossValidationEqualsRefittingWithoutEachWalk) {
    const Survey s = plainSurvey();
    const WifiEnvironment environment(s.building);
    ResidualKrigingOptions one;
    one.minLengthScale = one.maxLengthScale = 4.0;
    one.minNoiseRatio = one.maxNoiseRatio = 0.5;
    one.lengthScaleSteps = one.noiseRatioSteps = 1;
    one.kernelCutoff = 100.0;  // no truncation: the refit below must be exact
    const SurveyResiduals residuals = collectSurveyResiduals(environment, s.models, s.readingsOf, s.observations, one);
    const std::optional<KrigingSelection> selection = selectKrigingHyperparameters(residuals, one);
    ASSERT_TRUE(selection.has_value());
    EXPECT_EQ(selection->candidates, 1);
    EXPECT_DOUBLE_EQ(selection->parameters.lengthScale, 4.0);
    EXPECT_NEAR(selection->parameters.noiseVariance / selection->parameters.signalVariance, 0.5, 1e-12);

    double squared = 0.0;
    int count = 0;
    for (std::uint32_t held = 0; held < residuals.sources.size(); ++held) {
        SurveyResiduals rest = residuals;
        FloorSurveyResiduals& f = rest.floors.front();
        const FloorSurveyResiduals& all = residuals.floors.front();
        f.positions.clear();
        f.source.clear();
        f.residual.clear();
        f.kind.clear();
        std::vector<PredictionPoint> heldOut;
        std::vector<std::size_t> heldIndex;
        for (std::size_t j = 0; j < all.placeCount(); ++j) {
            if (all.source[j] == held) {
                heldOut.push_back({0, {all.positions[j].x, all.positions[j].y, 1.2}});
                heldIndex.push_back(j);
                continue;
            }
            f.positions.push_back(all.positions[j]);
            f.source.push_back(all.source[j]);
        }
        for (std::size_t c = 0; c < all.models.size(); ++c)
            for (std::size_t j = 0; j < all.placeCount(); ++j)
                if (all.source[j] != held) f.residual.push_back(all.residual[c * all.placeCount() + j]);
        f.kind.assign(f.residual.size(), SurveyResidualKind::Detected);
        const ResidualKriging kriging = fitResidualKriging(rest, selection->parameters, one);
        std::vector<double> correction(heldOut.size() * 2, 0.0);
        applyResidualKriging(kriging, heldOut, correction);
        for (std::size_t i = 0; i < heldOut.size(); ++i) {
            for (std::size_t c = 0; c < 2; ++c) {
                squared += std::pow(all.residual[c * all.placeCount() + heldIndex[i]] - correction[i * 2 + c], 2);
                ++count;
            }
        }
    }
    EXPECT_EQ(count, selection->scoredReadings);
    EXPECT_NEAR(std::sqrt(squared / count), selection->crossValidatedRmse, 1e-9);
}

// A 2 x 2 grid, then its refinement, scored on the workers: the choice is no worse than any grid
// point scored alone (one candidate, one piece), and the same bits every time. The small grid is
// what runs under ThreadSanitizer (scripts/test-threads.sh); the default grid's tests do not.
TEST(ResidualKriging, TheCandidatesScoredInParallelGiveTheBestOfTheGrid) {
    const Survey s = plainSurvey();
    const WifiEnvironment environment(s.building);
    ResidualKrigingOptions grid;
    grid.minLengthScale = 2.0;
    grid.maxLengthScale = 8.0;
    grid.minNoiseRatio = 0.1;
    grid.maxNoiseRatio = 1.0;
    grid.lengthScaleSteps = grid.noiseRatioSteps = 2;
    const SurveyResiduals residuals = collectSurveyResiduals(environment, s.models, s.readingsOf, s.observations, grid);
    const std::optional<KrigingSelection> selection = selectKrigingHyperparameters(residuals, grid);
    ASSERT_TRUE(selection.has_value());
    EXPECT_GT(selection->candidates, 4);
    for (double length : {grid.minLengthScale, grid.maxLengthScale}) {
        for (double ratio : {grid.minNoiseRatio, grid.maxNoiseRatio}) {
            ResidualKrigingOptions one = grid;
            one.minLengthScale = one.maxLengthScale = length;
            one.minNoiseRatio = one.maxNoiseRatio = ratio;
            one.lengthScaleSteps = one.noiseRatioSteps = 1;
            const std::optional<KrigingSelection> alone = selectKrigingHyperparameters(residuals, one);
            ASSERT_TRUE(alone.has_value());
            EXPECT_EQ(alone->scoredReadings, selection->scoredReadings);
            EXPECT_LE(selection->crossValidatedRmse, alone->crossValidatedRmse) << length << " m, ratio " << ratio;
        }
    }
    const std::optional<KrigingSelection> again = selectKrigingHyperparameters(residuals, grid);
    ASSERT_TRUE(again.has_value());
    EXPECT_EQ(std::memcmp(&again->parameters, &selection->parameters, sizeof(KrigingHyperparameters)), 0);
    EXPECT_EQ(std::memcmp(&again->crossValidatedRmse, &selection->crossValidatedRmse, sizeof(double)), 0);
}

TEST(ResidualKriging, TruncatingTheKernelAtFiveLengthScalesChangesTheMapByLittle) {
    const Survey s = plainSurvey();
    const WifiEnvironment environment(s.building);
    const SurveyResiduals residuals = collectSurveyResiduals(environment, s.models, s.readingsOf, s.observations);
    // A length scale short against the survey (40 × 32 m), so that the cutoff (15 m) bites.
    const KrigingHyperparameters parameters{.lengthScale = 3.0, .signalVariance = 9.0, .noiseVariance = 4.0};
    ResidualKrigingOptions untruncated;
    untruncated.kernelCutoff = 100.0;
    const ResidualKriging cut = fitResidualKriging(residuals, parameters);
    const ResidualKriging full = fitResidualKriging(residuals, parameters, untruncated);
    ASSERT_DOUBLE_EQ(cut.cutoffDistance, 15.0);
    std::vector<PredictionPoint> points;
    for (double x = 0.25; x < 80.0; x += 1.5)
        for (double y = 0.5; y < 40.0; y += 3.0) points.push_back({0, {x, y, 1.2}});
    std::vector<double> a(points.size() * 2, 0.0);
    std::vector<double> b = a;
    const std::vector<double> sigmaA = applyResidualKriging(cut, points, a);
    const std::vector<double> sigmaB = applyResidualKriging(full, points, b);
    double worst = 0.0;
    double worstSigma = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::abs(a[i] - b[i]));
    for (std::size_t i = 0; i < points.size(); ++i) worstSigma = std::max(worstSigma, std::abs(sigmaA[i] - sigmaB[i]));
    std::printf("truncation at 5 l: largest change %.4f dB in the map, %.4f dB in sigma\n", worst, worstSigma);
    EXPECT_LT(worst, 0.05);
    EXPECT_LT(worstSigma, 0.05);
}

TEST(ResidualKriging, TheSameInputGivesTheSameBitsInAnyPointOrder) {
    const Survey s = makeSurvey(3.0, -80.0, [](std::size_t, Vec3) { return false; });
    const WifiEnvironment environment(s.building);
    const std::optional<SurveyCorrection> a = fitSurveyCorrection(environment, s.models, s.readingsOf, s.observations);
    const std::optional<SurveyCorrection> b = fitSurveyCorrection(environment, s.models, s.readingsOf, s.observations);
    ASSERT_TRUE(a && b);
    EXPECT_GT(a->censored, 0);  // readings below −80 dBm are not reported
    EXPECT_EQ(a->kriging.parameters.lengthScale, b->kriging.parameters.lengthScale);
    EXPECT_EQ(a->kriging.parameters.signalVariance, b->kriging.parameters.signalVariance);
    EXPECT_EQ(a->kriging.parameters.noiseVariance, b->kriging.parameters.noiseVariance);
    std::vector<PredictionPoint> points;
    for (double x = 0.3; x < 60.0; x += 0.7)
        for (double y = 0.3; y < 40.0; y += 2.1) points.push_back({0, {x, y, 1.2}});
    std::vector<PredictionPoint> reversed(points.rbegin(), points.rend());
    std::vector<double> va = modelAt(s, points);
    std::vector<double> vb = modelAt(s, reversed);
    const std::vector<double> sa = applyResidualKriging(a->kriging, points, va);
    const std::vector<double> sb = applyResidualKriging(b->kriging, reversed, vb);
    const std::size_t n = points.size();
    for (std::size_t p = 0; p < n; ++p) {
        ASSERT_EQ(sa[p], sb[n - 1 - p]);
        for (std::size_t m = 0; m < 2; ++m) ASSERT_EQ(va[p * 2 + m], vb[(n - 1 - p) * 2 + m]);
    }
}

TEST(ResidualKriging, BadOptionsAndSizesAreRefused) {
    const Survey s = plainSurvey();
    const WifiEnvironment environment(s.building);
    ResidualKrigingOptions bad;
    bad.minLengthScale = 0.0;
    EXPECT_THROW(fitSurveyCorrection(environment, s.models, s.readingsOf, s.observations, bad), std::invalid_argument);
    bad = {};
    bad.maxNoiseRatio = bad.minNoiseRatio / 2;
    EXPECT_THROW(fitSurveyCorrection(environment, s.models, s.readingsOf, s.observations, bad), std::invalid_argument);
    EXPECT_THROW(collectSurveyResiduals(environment, s.models, {0}, s.observations), std::invalid_argument);
    EXPECT_THROW(collectSurveyResiduals(environment, s.models, {0, 7}, s.observations), std::invalid_argument);
    const std::optional<SurveyCorrection> c = fitSurveyCorrection(environment, s.models, s.readingsOf, s.observations);
    ASSERT_TRUE(c.has_value());
    std::vector<double> wrong(3, 0.0);
    EXPECT_THROW(applyResidualKriging(c->kriging, {{0, {1, 1, 1}}}, wrong), std::invalid_argument);
    EXPECT_THROW(fitResidualKriging(collectSurveyResiduals(environment, s.models, s.readingsOf, s.observations),
                                    KrigingHyperparameters{.lengthScale = 3.0, .signalVariance = 0.0, .noiseVariance = 1.0}),
                 std::invalid_argument);
}

// One walk only: nothing to hold out against, so nothing to learn.
TEST(ResidualKriging, ASurveyOfOneWalkGivesNoCorrection) {
    Survey s = plainSurvey();
    for (ObservationPlace& p : s.observations.places) p.sourceId = "walk-0";
    EXPECT_FALSE(fitSurveyCorrection(WifiEnvironment(s.building), s.models, s.readingsOf, s.observations).has_value());
}

}  // namespace
}  // namespace libfloor
