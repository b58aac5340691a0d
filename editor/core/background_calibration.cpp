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

Vec2 backgroundPoint(const FloorBackground& background, double u, double v) {
    const double radians = background.rotationDeg * std::numbers::pi / 180.0;
    const Vec2 local{u * background.width, v * background.height};
    return background.position + Vec2{std::cos(radians) * local.x - std::sin(radians) * local.y,
                                      std::sin(radians) * local.x + std::cos(radians) * local.y};
}

}  // namespace libfloor::editor
