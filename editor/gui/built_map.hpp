// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The result of "Build map": the bundle bytes as libfloor's map compiler makes them, opened
// with the runtime's reader for the overlays (navigation mesh and grid, Wi-Fi predictions)
// and for routing between two clicked points.

#include <libfloor/diagnostics.hpp>

#include <libfloor_rt/map_bundle.hpp>

#include <QColor>
#include <QPolygonF>

#include <cstddef>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace libfloor::editor {

struct BuiltMap {
    std::vector<std::byte> bytes;  // the bundle file; the reader below views into it
    rt::MapBundle bundle;
    std::vector<Diagnostic> diagnostics;
    bool ok = false;
    std::string summary;           // one line for the status bar

    // Scene-coordinate overlays for one floor (by id); empty when the floor is not in the map.
    std::vector<QPolygonF> navTriangles(const std::string& floorId) const;
    std::vector<QPointF> gridPoints(const std::string& floorId) const;
    // Mesh triangles of the floor coloured by the predicted RSSI of one access point.
    std::vector<std::pair<QPolygonF, QColor>> heatmap(const std::string& floorId, const std::string& accessPointId) const;
    // Mesh triangles of the floor coloured by how many access points the phone hears there at
    // `thresholdDbm` or stronger (the mean over the triangle's corners): where the filter has too
    // few to weigh particles by, a survey or another access point helps.
    std::vector<std::pair<QPolygonF, QColor>> coverage(const std::string& floorId, double thresholdDbm = -80.0) const;
    // How many access points are predicted at `thresholdDbm` or stronger at each mesh vertex.
    std::vector<int> audibleAccessPoints(double thresholdDbm) const;
};

// Access points heard above the coverage threshold, red (none) through yellow to green
// (kGoodCoverage or more: enough to fix a position from Wi-Fi alone).
inline constexpr int kGoodCoverage = 4;
QColor coverageColour(double accessPoints);

// The colour of a signal strength, from weak (-100 dBm, blue) to strong (-30 dBm, red).
QColor rssiColour(double dbm);

}  // namespace libfloor::editor
