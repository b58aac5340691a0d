// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/background_calibration.hpp"

#include "core/element_properties.hpp"

#include <cmath>
#include <numbers>

namespace libfloor::editor {

std::optional<FloorBackground> calibrateBackground(const FloorBackground& background, Vec2 first, Vec2 second,
                                                   double distance, std::string* error) {
    const double measured = libfloor::distance(first, second);
    if (!(measured > 1e-9)) {
        if (error) *error = "the two calibration points coincide; click two points some distance apart";
        return std::nullopt;
    }
    if (!(distance > 0.0) || !std::isfinite(distance)) {
        if (error) *error = "the distance must be a positive number of metres, not " + formatNumber(distance);
        return std::nullopt;
    }
    const double scale = distance / measured;
    FloorBackground result = background;
    result.width *= scale;
    result.height *= scale;
    result.position = first + (background.position - first) * scale;
    return result;
}

namespace {

bool isWgs84(GeoPosition p) {
    return std::isfinite(p.latitude) && std::isfinite(p.longitude) && std::abs(p.latitude) <= 90.0 &&
           std::abs(p.longitude) <= 180.0;
}

std::string describe(GeoPosition p) { return formatNumber(p.latitude) + ", " + formatNumber(p.longitude); }

}  // namespace

std::optional<FloorBackground> placeBackgroundByGeoreference(const FloorBackground& background,
                                                             const Georeference& georeference, GeoPosition southWest,
                                                             GeoPosition northEast, std::string* error) {
    const std::optional<GeoOrigin> origin = effectiveGeoOrigin(georeference);
    if (!origin) {
        if (error)
            *error = "the building is not georeferenced; set its georeference origin first (building properties, with "
                     "nothing selected) or calibrate the background by two points";
        return std::nullopt;
    }
    if (!isWgs84(southWest) || !isWgs84(northEast)) {
        if (error)
            *error = "corners must be latitude, longitude in degrees (|latitude| <= 90, |longitude| <= 180), not " +
                     describe(southWest) + " and " + describe(northEast);
        return std::nullopt;
    }
    if (!(northEast.latitude > southWest.latitude) || !(northEast.longitude > southWest.longitude)) {
        if (error)
            *error = "the north-east corner (" + describe(northEast) + ") must lie north and east of the south-west corner (" +
                     describe(southWest) + ")";
        return std::nullopt;
    }
    // The image's extent in east/north metres, measured on the tangent plane at its own corner.
    const GeoOrigin atCorner{southWest.latitude, southWest.longitude, 0.0, {}, 0.0};
    const Vec2 extent = planPointOf(atCorner, northEast);
    FloorBackground result = background;
    result.position = planPointOf(*origin, southWest);
    result.width = extent.x;
    result.height = extent.y;
    // The image's x axis points east; the plan's x axis is east turned by the origin's rotation.
    result.rotationDeg = -origin->rotationDeg;
    return result;
}

Vec2 backgroundPoint(const FloorBackground& background, double u, double v) {
    const double radians = background.rotationDeg * std::numbers::pi / 180.0;
    const Vec2 local{u * background.width, v * background.height};
    return background.position + Vec2{std::cos(radians) * local.x - std::sin(radians) * local.y,
                                      std::sin(radians) * local.x + std::cos(radians) * local.y};
}

}  // namespace libfloor::editor
