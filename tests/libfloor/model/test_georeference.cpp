// SPDX-License-Identifier: GPL-3.0-or-later
#include <libfloor/model/georeference.hpp>

#include <gtest/gtest.h>

#include <cmath>

using namespace libfloor;

namespace {

GeoOrigin madrid(double rotationDeg) {
    GeoOrigin o;
    o.latitude = 40.4168;
    o.longitude = -3.7038;
    o.altitude = 650.0;
    o.local = {12.0, -7.5, 0.0};
    o.rotationDeg = rotationDeg;
    return o;
}

double planDistance(Vec2 a, Vec2 b) { return std::hypot(a.x - b.x, a.y - b.y); }

}  // namespace

TEST(Georeference, OriginMapsToItsLocalPoint) {
    const GeoOrigin o = madrid(30.0);
    const Vec2 p = planPointOf(o, {o.latitude, o.longitude});
    EXPECT_NEAR(p.x, 12.0, 1e-9);
    EXPECT_NEAR(p.y, -7.5, 1e-9);
}

TEST(Georeference, NorthAndEastFollowTheRotation) {
    // Rotation 90°: the plan's x axis points north, so a point 100 m north lies 100 m along +x.
    const GeoOrigin o = madrid(90.0);
    const double metresPerDegreeLatitude = 111042.65;  // at 40.4168° N (WGS-84 meridian arc)
    const Vec2 north = planPointOf(o, {o.latitude + 100.0 / metresPerDegreeLatitude, o.longitude});
    EXPECT_NEAR(north.x - 12.0, 100.0, 0.05);
    EXPECT_NEAR(north.y + 7.5, 0.0, 1e-6);
    // East is then −y.
    const GeoPosition eastGeo = geoPositionOf(madrid(0.0), {112.0, -7.5});
    const Vec2 east = planPointOf(o, eastGeo);
    EXPECT_NEAR(east.x - 12.0, 0.0, 1e-6);
    EXPECT_NEAR(east.y + 7.5, -100.0, 1e-6);
}

TEST(Georeference, PlanToGeoAndBackIsExactToAMillimetreOverAKilometre) {
    for (double rotation : {0.0, 17.0, -63.0, 180.0}) {
        const GeoOrigin o = madrid(rotation);
        for (Vec2 p : {Vec2{0, 0}, Vec2{1000, 0}, Vec2{-350, 820}, Vec2{700, -700}}) {
            const Vec2 back = planPointOf(o, geoPositionOf(o, p));
            EXPECT_LT(planDistance(back, p), 1e-3) << "rotation " << rotation << " at " << p.x << ", " << p.y;
        }
    }
}

TEST(Georeference, OriginIsFittedToCorrespondences) {
    const GeoOrigin truth = madrid(-25.0);
    Georeference g;
    for (Vec2 p : {Vec2{0, 0}, Vec2{80, 10}, Vec2{40, 60}}) {
        const GeoPosition geo = geoPositionOf(truth, p);
        g.correspondences.push_back({geo.latitude, geo.longitude, 650.0, {p.x, p.y, 0.0}});
    }
    const std::optional<GeoOrigin> fitted = effectiveGeoOrigin(g);
    ASSERT_TRUE(fitted);
    EXPECT_NEAR(fitted->rotationDeg, -25.0, 1e-4);  // tangent planes at two nearby points differ by µm
    for (Vec2 p : {Vec2{0, 0}, Vec2{80, 10}, Vec2{-200, 150}}) {
        const Vec2 viaFit = planPointOf(*fitted, geoPositionOf(truth, p));
        EXPECT_LT(planDistance(viaFit, p), 2e-3) << p.x << ", " << p.y;
    }
}

TEST(Georeference, GivenOriginWinsAndTooFewCorrespondencesPlaceNothing) {
    Georeference g;
    EXPECT_FALSE(effectiveGeoOrigin(g));
    g.correspondences.push_back({40.0, -3.0, 0.0, {1.0, 2.0, 0.0}});
    EXPECT_FALSE(effectiveGeoOrigin(g));
    g.correspondences.push_back({40.0, -3.0, 0.0, {1.0, 2.0, 0.0}});  // the same place twice
    EXPECT_FALSE(effectiveGeoOrigin(g));
    g.origin = madrid(10.0);
    ASSERT_TRUE(effectiveGeoOrigin(g));
    EXPECT_EQ(*effectiveGeoOrigin(g), madrid(10.0));
}
