// SPDX-License-Identifier: GPL-3.0-or-later
// The fitting on the project's own synthetic survey (libfloor generate: generateBuilding and
// synthesizeReferences, the model documented in samples/README.md: log-distance with 15 dB per
// floor, 3 dB Gaussian shadowing, readings rounded to whole dBm and cut at −95 dBm). The truth
// is known, so parameters, positions and the model choice on held-out references are checked.
#include <libfloor/generate/building_generator.hpp>
#include <libfloor/wifi/fit_report.hpp>
#include <libfloor/wifi/model_fitting.hpp>
#include <libfloor/wifi/propagation_model.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

namespace libfloor {
namespace {

Building surveyedBuilding() {
    Building b = generateBuilding({.floors = 3, .width = 40, .depth = 24, .accessPoints = 6, .seed = 3});
    synthesizeReferences(b, {.count = 150, .scansPerReference = 2, .seed = 9});
    return b;
}

const ModelReport& reportOf(const WifiFitReport& report, WifiModelKind kind) {
    for (const ModelReport& m : report.models) {
        if (m.kind == kind) return m;
    }
    throw std::logic_error("model not in the report");
}

// Known positions: the closed-form fit recovers P0, γ and the floor attenuation of the survey
// model. Two things bias single access points: the censoring at −95 dBm (far readings through
// slabs that happen to be strong are kept, weak ones dropped, so slabs look weaker), and the
// survey model counting a floor wherever its elevation lies between AP and phone, where the
// Wi-Fi model counts a slab only inside the slab's area (rays through the stairwell cut-out pass
// freely), which affects the APs next to the stairwell. Hence per AP 3.5 dB on P0, 0.2 on γ,
// 2.5 dB on the slab and 1 dB above the noise; over all APs 1 dB on P0, 0.1 on γ and 2 dB on the
// slab.
TEST(WifiSyntheticSurvey, RecoversTheSurveyModelAtKnownPositions) {
    Building b = surveyedBuilding();
    WifiFitRequest request;
    request.kinds = {WifiModelKind::Ldc};
    request.split = ReferenceSplitMode::None;
    const WifiFitReport report = fitWifiModels(b, request);
    ASSERT_EQ(report.models.front().modelledAccessPoints, 6);
    const SurveyModel truth;
    double txPower = 0.0;
    double exponent = 0.0;
    double slab = 0.0;
    for (const AccessPoint& ap : b.accessPoints) {
        SCOPED_TRACE(ap.id);
        ASSERT_EQ(ap.models.size(), 1u);
        const WifiModelParams& m = ap.models.front();
        EXPECT_NEAR(m.txPower, truth.txPower, 3.5);
        EXPECT_NEAR(m.exponent, truth.exponent, 0.2);
        EXPECT_NEAR(m.floorAttenuation, -truth.floorAttenuation, 2.5);
        EXPECT_LT(m.rmse, truth.noiseSigma + 1.0);
        txPower += m.txPower / 6;
        exponent += m.exponent / 6;
        slab += m.floorAttenuation / 6;
    }
    EXPECT_NEAR(txPower, truth.txPower, 1.0);
    EXPECT_NEAR(exponent, truth.exponent, 0.1);
    EXPECT_NEAR(slab, -truth.floorAttenuation, 2.0);
}

// Unknown positions (hidden after the survey): the two-stage search puts every AP on its true
// floor and within 2.5 m horizontally of its true place.
TEST(WifiSyntheticSurvey, RecoversHiddenAccessPointPositions) {
    Building b = surveyedBuilding();
    const std::vector<AccessPoint> truth = b.accessPoints;
    for (AccessPoint& ap : b.accessPoints) {
        ap.position.reset();
        ap.floor.clear();
    }
    WifiFitRequest request;
    request.kinds = {WifiModelKind::Ldc};
    request.split = ReferenceSplitMode::None;
    fitWifiModels(b, request);
    for (std::size_t i = 0; i < b.accessPoints.size(); ++i) {
        SCOPED_TRACE(truth[i].id);
        ASSERT_EQ(b.accessPoints[i].models.size(), 1u);
        const WifiModelParams& m = b.accessPoints[i].models.front();
        ASSERT_TRUE(m.position.has_value());
        EXPECT_EQ(m.floor, truth[i].floor);
        EXPECT_LT(distance(xy(*m.position), xy(*truth[i].position)), 2.5);
        EXPECT_NEAR(m.exponent, 2.5, 0.4);
        EXPECT_NEAR(m.floorAttenuation, -15.0, 3.0);
    }
}

// Held-out references pick the model the data came from: with slabs (ldc) far better than
// without (ld), close to the noise; walls (ldcw) add nothing the data has, and do not help.
TEST(WifiSyntheticSurvey, HeldOutReferencesPreferTheSlabModel) {
    Building b = surveyedBuilding();
    for (AccessPoint& ap : b.accessPoints) {
        ap.position.reset();
        ap.floor.clear();
    }
    WifiFitRequest request;
    request.kinds = {WifiModelKind::Ld, WifiModelKind::Ldc, WifiModelKind::Ldcw, WifiModelKind::LdcPerFloor};
    request.split = ReferenceSplitMode::BySource;
    request.testFraction = 0.3;
    request.seed = 4;
    request.writeBack = false;
    const WifiFitReport report = fitWifiModels(b, request);
    std::cout << formatRmseTable(report);
    const double ld = *reportOf(report, WifiModelKind::Ld).testRmse;
    const double ldc = *reportOf(report, WifiModelKind::Ldc).testRmse;
    const double ldcw = *reportOf(report, WifiModelKind::Ldcw).testRmse;
    EXPECT_LT(ldc, ld - 2.0);
    EXPECT_LT(ldc, 3.6);  // 3 dB noise plus rounding and censoring
    EXPECT_GT(ldcw, ldc - 0.3);
}

}  // namespace
}  // namespace libfloor
