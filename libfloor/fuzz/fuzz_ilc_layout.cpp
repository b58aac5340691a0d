// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer target: the ILC layout importer on floor folders written from arbitrary bytes. The
// input is up to four parts separated by the byte 0x1e (ASCII record separator): F1's
// geojson_map.json, F1's floor_info.json, B1's geojson_map.json, B1's floor_info.json. A part
// that is missing leaves its file out; B1's folder is imported only when its geojson_map.json is
// given. The importer must never crash, hang or trip a sanitizer, and keeps the importers'
// promises (fuzz_common.hpp).

#include "fuzz_common.hpp"

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::string_view rest(reinterpret_cast<const char*>(data), size);
    std::vector<std::string_view> parts;
    while (parts.size() < 4) {
        const std::size_t separator = rest.find('\x1e');
        parts.push_back(rest.substr(0, separator));
        if (separator == std::string_view::npos) break;
        rest.remove_prefix(separator + 1);
    }
    const std::filesystem::path site = libfloor::fuzz::scratchFolder("ilc");
    std::vector<std::string> floors;
    for (std::size_t floor = 0; floor < 2 && 2 * floor < parts.size(); ++floor) {
        const std::filesystem::path folder = site / (floor == 0 ? "F1" : "B1");
        std::filesystem::create_directories(folder);
        libfloor::fuzz::writeFile(folder / "geojson_map.json", parts[2 * floor]);
        if (2 * floor + 1 < parts.size()) libfloor::fuzz::writeFile(folder / "floor_info.json", parts[2 * floor + 1]);
        floors.push_back(folder.string());
    }
    libfloor::fuzz::checkImport(libfloor::importIlcLayout(floors));
    return 0;
}
