// SPDX-License-Identifier: Apache-2.0
#pragma once

// The office and museum samples' map bundles (with the grid), which mapcompiler compiles at
// build time into FLOOR_SAMPLE_BUNDLE_DIR (tests/runtime/CMakeLists.txt), read once per test
// program the way an app reads them. Through a file, so that a runtime-only build (-m32)
// tests the same bytes as the 64-bit one.

#include <libfloor_rt/localizer/localizer_map.hpp>
#include <libfloor_rt/map_bundle.hpp>

#include <cstring>
#include <fstream>
#include <iterator>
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

inline std::string sampleBundlePath(const std::string& name) {
    return std::string(FLOOR_SAMPLE_BUNDLE_DIR) + "/" + name + ".floorbundle";
}

inline const SampleBundle& sampleBundle(const std::string& name) {
    static std::map<std::string, std::unique_ptr<SampleBundle>> cache;
    auto& slot = cache[name];
    if (slot) return *slot;
    slot = std::make_unique<SampleBundle>();
    SampleBundle& s = *slot;
    const std::string path = sampleBundlePath(name);
    std::ifstream in(path, std::ios::binary);
    const std::vector<char> text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    if (!in.good() && !in.eof()) {
        s.error = "cannot read " + path;
        return s;
    }
    if (text.empty()) {
        s.error = "cannot read " + path + " (empty or missing: the build compiles it with mapcompiler)";
        return s;
    }
    s.bytes.resize(text.size());
    std::memcpy(s.bytes.data(), text.data(), text.size());
    if (s.bundle.open(s.bytes) != Status::Ok) {
        s.error = "cannot open " + path + ": " + s.bundle.detail();
        return s;
    }
    s.map = localizerMapOf(s.bundle);
    s.error = checkLocalizerMap(s.map);
    return s;
}

}  // namespace libfloor::rt::test
