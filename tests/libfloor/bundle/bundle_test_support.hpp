// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Shared by the bundle tests: the samples' bundles built once per test binary, and 8-byte
// aligned copies of bytes (what a mapped file gives the reader).

#include <libfloor/bundle/map_build.hpp>
#include <libfloor/io/floorplan_json.hpp>

#include <cstdint>
#include <cstring>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace libfloor::testing {

struct AlignedBytes {
    explicit AlignedBytes(std::span<const std::byte> bytes) : storage(bytes.size() / 8 + 1), size(bytes.size()) {
        if (!bytes.empty()) std::memcpy(storage.data(), bytes.data(), bytes.size());
    }
    std::span<const std::byte> span() const { return {reinterpret_cast<const std::byte*>(storage.data()), size}; }
    std::byte* data() { return reinterpret_cast<std::byte*>(storage.data()); }
    std::vector<std::uint64_t> storage;
    std::size_t size;
};

inline Building loadSample(const std::string& relativePath) {
    LoadResult loaded = loadFloorplan(std::string(FLOOR_SOURCE_DIR) + "/" + relativePath);
    if (!loaded.building) throw std::runtime_error(relativePath + " does not load");
    return std::move(*loaded.building);
}

inline const Building& officeBuilding() {
    static const Building building = loadSample("samples/office/office.floorplan.json");
    return building;
}

inline const MapBuildResult& officeBundle() {
    // With the grid (off by default), so the tests see every chunk kind.
    static const MapBuildResult result = buildMapBundle(officeBuilding(), MapBuildOptions{.includeGrid = true});
    return result;
}

}  // namespace libfloor::testing
