// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// SVG pictures of predicted signal strength on one floor: a heatmap per access point, and a
// coverage map (strongest signal, and how many access points are above a threshold). Cells of
// the floor's area are coloured, the walls drawn on top, with a colour legend. The text is
// deterministic (fixed number format, no time stamps).

#include <libfloor/model/building.hpp>
#include <libfloor/wifi/propagation_model.hpp>
#include <libfloor/wifi/wifi_environment.hpp>

#include <cstddef>
#include <string>
#include <vector>

namespace libfloor {

struct HeatmapOptions {
    double cellSize = 1.0;           // metres
    double phoneHeight = 1.2;        // floor-local z of the predictions
    double minRssi = -100.0;         // colour scale, dBm
    double maxRssi = -30.0;
    double coverageThreshold = -80.0;  // dBm, for the access-point count
    double pixelsPerMetre = 6.0;
};

// `floor` is the environment's floor index, which is also the building's floor index.
std::string heatmapSvg(const Building& building, const WifiEnvironment& environment, const AccessPointModel& model,
                       std::size_t floor, const HeatmapOptions& options = {});

std::string coverageSvg(const Building& building, const WifiEnvironment& environment,
                        const std::vector<AccessPointModel>& models, std::size_t floor,
                        const HeatmapOptions& options = {});

}  // namespace libfloor
