// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Conversions between WGS-84 and the building frame (thesis eq. 2.1: a reference point with
// its plan coordinates and a rotation). Positions are mapped on the tangent plane at the
// origin with the ellipsoid's radii of curvature there: for a building (a few km at most) the
// error stays below a centimetre, and no map projection library is needed.

#include <libfloor/model/building.hpp>

#include <optional>

namespace libfloor {

struct GeoPosition {
    double latitude = 0.0;   // degrees, WGS-84
    double longitude = 0.0;
    friend bool operator==(const GeoPosition&, const GeoPosition&) = default;
};

// The building-frame point (x, y) of a WGS-84 position.
Vec2 planPointOf(const GeoOrigin& origin, GeoPosition position);

// The WGS-84 position of a building-frame point.
GeoPosition geoPositionOf(const GeoOrigin& origin, Vec2 plan);

// The origin a georeference stands for: its origin when it has one, otherwise one fitted to
// its correspondences (two or more: the rotation and offset that best map them in the least
// squares sense, without scaling, since both sides are metric). nullopt when the building is
// not placed, or its correspondences all sit on one point.
std::optional<GeoOrigin> effectiveGeoOrigin(const Georeference& georeference);

}  // namespace libfloor
