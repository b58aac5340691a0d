// SPDX-License-Identifier: Apache-2.0
#pragma once

// The simulator's waypoint files (docs/floor-localize.md, "floor-localize simulate"): text, one
// stop a line, fields separated by spaces or tabs, '#' starts a comment:
//
//     x y floor [dwell_s] [via]
//
// x, y in metres of the building frame; floor the bundle's floor index, id or name; dwell_s the
// seconds to stand there (default 0); via how the leg into this stop changes floors: any
// (default), stairs or elevator. Errors name the file and line.

#include <libfloor_rt/simulation/walk_plan.hpp>

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace libfloor::rt {

class MapBundle;

struct WaypointLine {
    std::size_t line = 0;
    double x = 0.0;
    double y = 0.0;
    std::string floor;  // as written
    double dwellS = 0.0;
    FloorChange via = FloorChange::Any;
};

struct WaypointFileResult {
    bool ok = false;
    std::string error;  // "<source>:<line>: what is wrong"
    std::vector<WaypointLine> lines;
};

WaypointFileResult parseWaypointFile(std::string_view text, std::string_view sourceName);
WaypointFileResult readWaypointFile(const std::string& path);

struct ResolvedWaypoints {
    bool ok = false;
    std::string error;
    std::vector<SimWaypoint> stops;
};

// Floor tokens to the bundle's floor indices (an index, or a floor id or name).
ResolvedWaypoints resolveWaypoints(const WaypointFileResult& file, const MapBundle& bundle, std::string_view sourceName);

}  // namespace libfloor::rt
