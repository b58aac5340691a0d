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
};

// The colour of a signal strength, from weak (-100 dBm, blue) to strong (-30 dBm, red).
QColor rssiColour(double dbm);

}  // namespace libfloor::editor
