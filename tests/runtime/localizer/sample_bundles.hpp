// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The office and museum samples compiled into map bundles once per test program (the bundle
// writer is libfloor's; the localizer reads the bundle the way the phone does).

#include <libfloor/bundle/map_build.hpp>
#include <libfloor/io/floorplan_json.hpp>

#include <libfloor_rt/localizer/localizer_map.hpp>
#include <libfloor_rt/map_bundle.hpp>

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace libfloor::rt::test {

struct SampleBundle {
    std::string error;  // empty when usable
    std::vector<std::byte> bytes;
    MapBundle bundle;
    LocalizerMap map;
};

inline const SampleBundle& sampleBundle(const std::string& name) {
    static std::map<std::string, std::unique_ptr<SampleBundle>> cache;
    auto& slot = cache[name];
    if (slot) return *slot;
    slot = std::make_unique<SampleBundle>();
    SampleBundle& s = *slot;
    const std::string path = std::string(FLOOR_SOURCE_DIR) + "/samples/" + name + "/" + name + ".floorplan.json";
    const LoadResult loaded = loadFloorplan(path);
    if (!loaded.building) {
        s.error = "cannot load " + path;
        return s;
    }
    // With the grid (off by default): the grid filter's tests use it.
    const MapBuildResult built = buildMapBundle(*loaded.building, MapBuildOptions{.includeGrid = true});
    if (!built.ok) {
        s.error = "cannot build the bundle of " + path;
        for (const Diagnostic& d : built.diagnostics) s.error += "; " + d.message;
        return s;
    }
    s.bytes = built.bundle;
    if (s.bundle.open(s.bytes) != Status::Ok) {
        s.error = "cannot open the bundle of " + name + ": " + s.bundle.detail();
        return s;
    }
    s.map = localizerMapOf(s.bundle);
    s.error = checkLocalizerMap(s.map);
    return s;
}

}  // namespace libfloor::rt::test
