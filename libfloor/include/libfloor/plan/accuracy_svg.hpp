// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// A picture of one floor's expected-accuracy map: every navigation-mesh triangle filled by its
// bound (green good, through yellow, to red at and beyond `scaleMaxM`), the bundle's walls on
// top, access points (circles) and beacons (squares), proposed devices in magenta with their id,
// a colour legend in metres and the floor's figures. Deterministic text (fixed number format).

#include <libfloor/plan/accuracy_map.hpp>

#include <libfloor_rt/map_bundle.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace libfloor {

struct PlannedDevice {
    std::string id;
    bool beacon = false;
    std::uint16_t floor = 0;
    Vec2 position;
};

struct AccuracySvgOptions {
    double scaleMaxM = 10.0;  // the legend's top: bounds at or above it share the last colour
    double pixelsPerMetre = 8.0;
};

// Empty string for a floor the bundle does not have.
std::string accuracySvg(const rt::MapBundle& bundle, const AccuracyModel& model, const AccuracyMap& map,
                        std::uint16_t floor, const std::vector<PlannedDevice>& proposed = {},
                        const AccuracySvgOptions& options = {});

}  // namespace libfloor
