// SPDX-License-Identifier: GPL-3.0-or-later
#include <libfloor/model/georeference.hpp>

#include <cmath>

namespace libfloor {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kSemiMajorAxis = 6378137.0;       // WGS-84 a
constexpr double kEccentricitySquared = 6.69437999014e-3;

// Metres per radian of latitude (meridian) and of longitude (prime vertical) at `latitudeDeg`.
struct Radii {
    double meridian = 0.0;
    double normal = 0.0;
};

Radii radiiAt(double latitudeDeg) {
    const double phi = latitudeDeg * kPi / 180.0;
    const double w = 1.0 - kEccentricitySquared * std::sin(phi) * std::sin(phi);
    return {kSemiMajorAxis * (1.0 - kEccentricitySquared) / (w * std::sqrt(w)), kSemiMajorAxis / std::sqrt(w)};
}

// East and north metres of `position` from the origin's WGS-84 point.
Vec2 eastNorthOf(const GeoOrigin& origin, GeoPosition position) {
    const Radii r = radiiAt(origin.latitude);
    return {(position.longitude - origin.longitude) * kPi / 180.0 * r.normal * std::cos(origin.latitude * kPi / 180.0),
            (position.latitude - origin.latitude) * kPi / 180.0 * r.meridian};
}

}  // namespace

Vec2 planPointOf(const GeoOrigin& origin, GeoPosition position) {
    // rotationDeg turns east onto the plan's x axis, so a plan offset is east/north turned back.
    const Vec2 en = eastNorthOf(origin, position);
    const double theta = origin.rotationDeg * kPi / 180.0;
    return {origin.local.x + en.x * std::cos(theta) + en.y * std::sin(theta),
            origin.local.y - en.x * std::sin(theta) + en.y * std::cos(theta)};
}

GeoPosition geoPositionOf(const GeoOrigin& origin, Vec2 plan) {
    const double theta = origin.rotationDeg * kPi / 180.0;
    const double dx = plan.x - origin.local.x;
    const double dy = plan.y - origin.local.y;
    const double east = dx * std::cos(theta) - dy * std::sin(theta);
    const double north = dx * std::sin(theta) + dy * std::cos(theta);
    const Radii r = radiiAt(origin.latitude);
    // Written as the bundle's META chunk always computed it, so bundles stay byte-identical.
    const double cosPhi = std::cos(origin.latitude * kPi / 180.0);
    GeoPosition p;
    p.latitude = origin.latitude + north / r.meridian * 180.0 / kPi;
    p.longitude = origin.longitude + (std::abs(cosPhi) > 1e-12 ? east / (r.normal * cosPhi) * 180.0 / kPi : 0.0);
    return p;
}

std::optional<GeoOrigin> effectiveGeoOrigin(const Georeference& georeference) {
    if (georeference.origin) return georeference.origin;
    const auto& points = georeference.correspondences;
    if (points.size() < 2) return std::nullopt;
    // The first correspondence is the origin; fit the rotation of the others' east/north
    // offsets onto their plan offsets (2D Procrustes without scale).
    GeoOrigin origin;
    origin.latitude = points.front().latitude;
    origin.longitude = points.front().longitude;
    origin.altitude = points.front().altitude;
    Vec2 meanEn;
    Vec2 meanPlan;
    for (const GeoCorrespondence& c : points) {
        const Vec2 en = eastNorthOf(origin, {c.latitude, c.longitude});
        meanEn = {meanEn.x + en.x, meanEn.y + en.y};
        meanPlan = {meanPlan.x + c.local.x, meanPlan.y + c.local.y};
    }
    const double n = static_cast<double>(points.size());
    meanEn = {meanEn.x / n, meanEn.y / n};
    meanPlan = {meanPlan.x / n, meanPlan.y / n};
    double dot = 0.0;
    double cross = 0.0;
    for (const GeoCorrespondence& c : points) {
        const Vec2 en = eastNorthOf(origin, {c.latitude, c.longitude});
        const Vec2 a{en.x - meanEn.x, en.y - meanEn.y};
        const Vec2 b{c.local.x - meanPlan.x, c.local.y - meanPlan.y};
        dot += a.x * b.x + a.y * b.y;
        cross += a.x * b.y - a.y * b.x;
    }
    if (std::abs(dot) < 1e-12 && std::abs(cross) < 1e-12) return std::nullopt;
    const double phi = std::atan2(cross, dot);  // turns east/north onto the plan axes
    origin.rotationDeg = -phi * 180.0 / kPi;
    // The plan point of the first correspondence under the fitted rotation.
    const double c = std::cos(phi);
    const double s = std::sin(phi);
    origin.local = {meanPlan.x - (c * meanEn.x - s * meanEn.y), meanPlan.y - (s * meanEn.x + c * meanEn.y),
                    points.front().local.z};
    return origin;
}

}  // namespace libfloor
