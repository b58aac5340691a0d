// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The ILC floor frame (msilc-site1/README.md, "Coordinates"): lon/lat projected to Web Mercator
// (EPSG:3857), minus the projection of the outline's (min lon, min lat), times the cosine of the
// outline's mean latitude (which turns Mercator metres back into ground metres).

#include <libfloor/model/vec.hpp>

namespace libfloor {

inline constexpr double kWebMercatorRadius = 6378137.0;  // EPSG:3857 sphere radius, metres

// EPSG:3857 easting/northing of a WGS-84 lon/lat in degrees.
Vec2 webMercator(double longitudeDeg, double latitudeDeg);

struct IlcFloorFrame {
    double originLongitude = 0.0;  // min lon of the outline: local x = 0
    double originLatitude = 0.0;   // min lat of the outline: local y = 0
    double meanLatitude = 0.0;     // of the outline's vertices; sets the scale

    double scale() const;  // ground metres per Web Mercator metre
    Vec2 toLocal(double longitudeDeg, double latitudeDeg) const;
};

}  // namespace libfloor
