// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/simulation/waypoint_file.hpp>

#include "decimal_text.hpp"

#include <libfloor_rt/map_bundle.hpp>

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

namespace libfloor::rt {

namespace {

bool parseNumber(std::string_view text, double& out) {
    return decimal::parseWhole(text, out) && std::isfinite(out);
}

std::vector<std::string_view> splitFields(std::string_view line) {
    std::vector<std::string_view> fields;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
        if (i >= line.size()) break;
        std::size_t j = i;
        while (j < line.size() && line[j] != ' ' && line[j] != '\t' && line[j] != '\r') ++j;
        fields.push_back(line.substr(i, j - i));
        i = j;
    }
    return fields;
}

}  // namespace

WaypointFileResult parseWaypointFile(std::string_view text, std::string_view sourceName) {
    WaypointFileResult result;
    std::size_t number = 0;
    std::size_t begin = 0;
    const auto fail = [&](const std::string& what) {
        result.error = std::string(sourceName) + ":" + std::to_string(number) + ": " + what;
        result.lines.clear();
        return result;
    };
    while (begin <= text.size()) {
        const std::size_t end = std::min(text.find('\n', begin), text.size());
        std::string_view line = text.substr(begin, end - begin);
        ++number;
        begin = end + 1;
        if (const std::size_t hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
        const std::vector<std::string_view> f = splitFields(line);
        if (f.empty()) {
            if (end == text.size()) break;
            continue;
        }
        if (f.size() < 3) return fail("expected 'x y floor [dwell_s] [via]', found " + std::to_string(f.size()) + " field(s)");
        if (f.size() > 5) return fail("too many fields (" + std::to_string(f.size()) + "); expected 'x y floor [dwell_s] [via]'");
        WaypointLine w;
        w.line = number;
        if (!parseNumber(f[0], w.x)) return fail("x '" + std::string(f[0]) + "' is not a finite number");
        if (!parseNumber(f[1], w.y)) return fail("y '" + std::string(f[1]) + "' is not a finite number");
        w.floor = std::string(f[2]);
        std::size_t next = 3;
        if (f.size() > next && f[next] != "any" && f[next] != "stairs" && f[next] != "elevator") {
            if (!parseNumber(f[next], w.dwellS) || w.dwellS < 0.0 || w.dwellS > 3600.0)
                return fail("dwell '" + std::string(f[next]) + "' is not a number of seconds in [0, 3600]");
            ++next;
        }
        if (f.size() > next) {
            if (f[next] == "any") w.via = FloorChange::Any;
            else if (f[next] == "stairs") w.via = FloorChange::Stairs;
            else if (f[next] == "elevator") w.via = FloorChange::Elevator;
            else return fail("via '" + std::string(f[next]) + "' is not one of any, stairs, elevator");
            ++next;
        }
        if (next != f.size()) return fail("unexpected field '" + std::string(f[next]) + "' after the via field");
        result.lines.push_back(std::move(w));
        if (end == text.size()) break;
    }
    number = 0;
    if (result.lines.size() < 2) {
        result.error = std::string(sourceName) + ": a walk needs at least two waypoints, found " + std::to_string(result.lines.size());
        result.lines.clear();
        return result;
    }
    result.ok = true;
    return result;
}

WaypointFileResult readWaypointFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        WaypointFileResult r;
        r.error = path + ": cannot open the waypoint file";
        return r;
    }
    std::ostringstream text;
    text << in.rdbuf();
    return parseWaypointFile(text.str(), path);
}

ResolvedWaypoints resolveWaypoints(const WaypointFileResult& file, const MapBundle& bundle, std::string_view sourceName) {
    ResolvedWaypoints out;
    const int floorCount = static_cast<int>(bundle.metadata().floors.size());
    for (const WaypointLine& w : file.lines) {
        int floor = bundle.floorIndex(w.floor);
        if (floor < 0) {
            int index = -1;
            const auto r = std::from_chars(w.floor.data(), w.floor.data() + w.floor.size(), index);
            if (r.ec == std::errc() && r.ptr == w.floor.data() + w.floor.size() && index >= 0 && index < floorCount) floor = index;
        }
        if (floor < 0) {
            out.error = std::string(sourceName) + ":" + std::to_string(w.line) + ": floor '" + w.floor +
                        "' is neither a floor id or name of the bundle nor an index in [0, " + std::to_string(floorCount) + ")";
            out.stops.clear();
            return out;
        }
        SimWaypoint s;
        s.point = {w.x, w.y, 0.0, floor};
        s.dwellS = w.dwellS;
        s.via = w.via;
        out.stops.push_back(s);
    }
    out.ok = true;
    return out;
}

}  // namespace libfloor::rt
