// SPDX-License-Identifier: GPL-3.0-or-later
#include "web_mercator.hpp"

#include <cmath>
#include <numbers>

namespace libfloor {

namespace {
double radians(double degrees) { return degrees * std::numbers::pi / 180.0; }
}  // namespace

Vec2 webMercator(double longitudeDeg, double latitudeDeg) {
    return {kWebMercatorRadius * radians(longitudeDeg),
            kWebMercatorRadius * std::log(std::tan(std::numbers::pi / 4.0 + radians(latitudeDeg) / 2.0))};
}

double IlcFloorFrame::scale() const { return std::cos(radians(meanLatitude)); }

Vec2 IlcFloorFrame::toLocal(double longitudeDeg, double latitudeDeg) const {
    const Vec2 origin = webMercator(originLongitude, originLatitude);
    return (webMercator(longitudeDeg, latitudeDeg) - origin) * scale();
}

}  // namespace libfloor
