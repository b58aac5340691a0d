// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Two-point calibration of a floor background: the operator clicks two points of the image
// whose true distance is known (a wall, a dimension line) and types that distance.

#include <libfloor/model/building.hpp>
#include <libfloor/model/georeference.hpp>

#include <optional>
#include <string>

namespace libfloor::editor {

// Scales the background about `first` so that the points `first` and `second` (where the
// operator clicked, building frame, on the background as it lies now) end up `distance`
// metres apart. nullopt and `error` set for coincident points or a distance that is not > 0.
std::optional<FloorBackground> calibrateBackground(const FloorBackground& background, Vec2 first, Vec2 second,
                                                   double distance, std::string* error = nullptr);

// Places a north-up image (a map export, a site plan with known corner coordinates) whose
// bottom-left corner lies at `southWest` and top-right corner at `northEast` (WGS-84), through
// the building's georeference: position, size and rotation change, the rest is kept. nullopt
// and `error` set when the building is not placed or the corners are not south-west/north-east.
std::optional<FloorBackground> placeBackgroundByGeoreference(const FloorBackground& background,
                                                             const Georeference& georeference, GeoPosition southWest,
                                                             GeoPosition northEast, std::string* error = nullptr);

// The building-frame point of an image point given as fractions of its width and height
// (u to the right, v upwards from the bottom-left corner), with the background's rotation.
Vec2 backgroundPoint(const FloorBackground& background, double u, double v);

}  // namespace libfloor::editor
