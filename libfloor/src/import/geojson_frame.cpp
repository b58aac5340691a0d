// SPDX-License-Identifier: GPL-3.0-or-later
#include "geojson_frame.hpp"

#include "ring_simplicity.hpp"

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <limits>
#include <numbers>

namespace libfloor::geojson {

namespace {

constexpr double kSemiMajorAxis = 6378137.0;  // WGS-84 a
constexpr double kEccentricitySquared = 6.69437999014e-3;
constexpr double kFarFromOrigin = 1e4;  // m: local plans reaching past this are moved to the origin

std::string formatTolerance(double metres) {
    char text[32];
    std::snprintf(text, sizeof text, "%g m", metres);
    return text;
}

double radians(double degrees) { return degrees * std::numbers::pi / 180.0; }

Vec3 ecefOf(double longitudeDeg, double latitudeDeg) {
    const double phi = radians(latitudeDeg);
    const double lambda = radians(longitudeDeg);
    const double n = kSemiMajorAxis / std::sqrt(1.0 - kEccentricitySquared * std::sin(phi) * std::sin(phi));
    return {n * std::cos(phi) * std::cos(lambda), n * std::cos(phi) * std::sin(lambda),
            n * (1.0 - kEccentricitySquared) * std::sin(phi)};
}

template <typename Visit>
void forEachPosition(const std::vector<SourceFeature>& features, const std::function<bool(const SourceFeature&)>& counts,
                     Visit visit) {
    for (const SourceFeature& f : features) {
        if (!f.geometryValid || !counts(f)) continue;
        for (const Polygon& polygon : f.geometry.polygons) {
            for (const Ring& ring : polygon.rings) {
                for (const Position p : ring.points) visit(p);
            }
        }
        for (const Line& line : f.geometry.lines) {
            for (const Position p : line.points) visit(p);
        }
        for (const PointGeometry& point : f.geometry.points) visit(point.position);
    }
}

}  // namespace

TangentPlane::TangentPlane(double longitudeDeg, double latitudeDeg) : m_origin(ecefOf(longitudeDeg, latitudeDeg)) {
    const double phi = radians(latitudeDeg);
    const double lambda = radians(longitudeDeg);
    m_east = {-std::sin(lambda), std::cos(lambda), 0.0};
    m_north = {-std::sin(phi) * std::cos(lambda), -std::sin(phi) * std::sin(lambda), std::cos(phi)};
}

Vec2 TangentPlane::eastNorth(Position lonLat) const {
    const Vec3 d = ecefOf(lonLat.x, lonLat.y) - m_origin;
    return {dot(d, m_east), dot(d, m_north)};
}

Vec2 Frame::toPlan(Position position) const {
    const auto micrometre = [](double v) { return std::round(v * 1e6) / 1e6; };
    if (!plane) {
        if (offset == Vec2{} && scale == 1.0) return {position.x, position.y};
        // Rounded before the scale, so that corners drawn at one coordinate stay at one (and
        // midpoints of two corners land where a third corner between them is).
        return {micrometre(position.x - offset.x) * scale, micrometre(position.y - offset.y) * scale};
    }
    // Rounded to the micrometre: far below any survey's accuracy, and files stay readable.
    const Vec2 p = plane->eastNorth(position) + shift;
    return {std::round(p.x * 1e6) / 1e6, std::round(p.y * 1e6) / 1e6};
}

Frame makeFrame(const std::vector<SourceFeature>& features, bool wgs84,
                const std::function<bool(const SourceFeature&)>& counts) {
    Frame frame;
    constexpr double inf = std::numeric_limits<double>::infinity();
    if (!wgs84) {
        // Local metres stay as they are, unless the plan is far off its origin (projected metres
        // given as local): then its south-west corner moves to (0, 0), where every later stage
        // keeps its precision (the navigation mesh stores 32-bit floats).
        Vec2 low{inf, inf};
        Vec2 high{-inf, -inf};
        forEachPosition(features, counts, [&](Position p) {
            low = {std::min(low.x, p.x), std::min(low.y, p.y)};
            high = {std::max(high.x, p.x), std::max(high.y, p.y)};
        });
        const double reach = std::max({std::abs(low.x), std::abs(low.y), std::abs(high.x), std::abs(high.y)});
        if (std::isfinite(reach) && reach > kFarFromOrigin) frame.offset = low;
        return frame;
    }
    double minLon = inf, minLat = inf, maxLon = -inf, maxLat = -inf;
    forEachPosition(features, counts, [&](Position p) {
        minLon = std::min(minLon, p.x);
        maxLon = std::max(maxLon, p.x);
        minLat = std::min(minLat, p.y);
        maxLat = std::max(maxLat, p.y);
    });
    if (!std::isfinite(minLon)) return frame;  // no positions at all
    const double centreLon = (minLon + maxLon) / 2.0;
    const double centreLat = (minLat + maxLat) / 2.0;
    frame.plane = TangentPlane(centreLon, centreLat);
    Vec2 low{inf, inf};
    forEachPosition(features, counts, [&](Position p) {
        const Vec2 en = frame.plane->eastNorth(p);
        low = {std::min(low.x, en.x), std::min(low.y, en.y)};
    });
    frame.shift = Vec2{} - low;
    frame.origin = GeoOrigin{.latitude = centreLat,
                             .longitude = centreLon,
                             .altitude = 0.0,
                             .local = {frame.shift.x, frame.shift.y, 0.0},
                             .rotationDeg = 0.0};
    return frame;
}

std::vector<Vec2> planLine(const std::vector<Position>& points, const Frame& frame) {
    std::vector<Vec2> out;
    out.reserve(points.size());
    for (const Position p : points) {
        const Vec2 q = frame.toPlan(p);
        if (out.empty() || distance(out.back(), q) > 1e-9) out.push_back(q);
    }
    return out;
}

std::optional<std::vector<Vec2>> planRing(const Ring& ring, const Frame& frame, VertexSnapper& snapper,
                                          const SourceFeature& feature, ImportLog& log, RingOutcome* outcome) {
    const auto report = [&](RingOutcome value) {
        if (outcome) *outcome = value;
        return std::nullopt;
    };
    std::vector<Vec2> drawn = planLine(ring.points, frame);
    while (drawn.size() > 1 && distance(drawn.front(), drawn.back()) <= 1e-9) drawn.pop_back();
    if (drawn.size() >= 3 && !isSimpleRing(drawn)) {
        log.feature(Severity::Error, "geojson-self-intersection", feature, ring.pointer,
                    "ring crosses or touches itself", "split it into simple rings or move the crossing points apart");
        return report(RingOutcome::Invalid);
    }
    std::vector<Vec2> points = snapRing(drawn, snapper);
    if (const std::optional<std::string> defect = ringDefect(points)) {
        log.feature(Severity::Warning, "import-degenerate-ring", feature, ring.pointer,
                    "ring is left out: after snapping corners closer than " + formatTolerance(snapper.tolerance()) + ", " + *defect);
        return report(RingOutcome::Degenerate);
    }
    if (outcome) *outcome = RingOutcome::Usable;
    return points;
}

std::optional<std::vector<std::vector<Vec2>>> planPolygon(const Polygon& polygon, const Frame& frame, VertexSnapper& snapper,
                                                          const SourceFeature& feature, ImportLog& log) {
    std::vector<std::vector<Vec2>> rings;
    bool usable = true;
    for (std::size_t r = 0; r < polygon.rings.size(); ++r) {
        RingOutcome outcome = RingOutcome::Usable;
        std::optional<std::vector<Vec2>> points = planRing(polygon.rings[r], frame, snapper, feature, log, &outcome);
        if (!points) {
            // Check the other rings too, so that every problem is reported at once.
            if (outcome == RingOutcome::Invalid || r == 0) usable = false;
            continue;
        }
        rings.push_back(std::move(*points));
    }
    if (!usable) return std::nullopt;
    return rings;
}

double signedArea(const std::vector<Vec2>& ring) {
    double twice = 0.0;
    for (std::size_t i = 0; i < ring.size(); ++i) twice += cross(ring[i], ring[(i + 1) % ring.size()]);
    return twice / 2.0;
}

Vec2 centroidOf(const std::vector<Vec2>& ring) {
    const double area = signedArea(ring);
    Vec2 sum;
    for (std::size_t i = 0; i < ring.size(); ++i) {
        const Vec2 a = ring[i];
        const Vec2 b = ring[(i + 1) % ring.size()];
        sum = sum + (a + b) * cross(a, b);
    }
    return sum * (1.0 / (6.0 * area));
}

}  // namespace libfloor::geojson
