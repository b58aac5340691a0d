// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// What libfloor's import fuzz targets share: a promise check, a scratch folder of this process for
// the files an importer reads by path, and the checks every import result must pass.

#include <libfloor/diagnostics.hpp>
#include <libfloor/import/ilc_import.hpp>
#include <libfloor/io/floorplan_json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

#include <unistd.h>

namespace libfloor::fuzz {

inline void require(bool promise) {
    if (!promise) std::abort();
}

inline void requireNamed(const std::vector<Diagnostic>& diagnostics) {
    for (const Diagnostic& d : diagnostics) require(!d.code.empty() && !d.message.empty());
}

// A folder of its own for this process (libFuzzer's -jobs/-fork run several at once), emptied
// for each input.
inline std::filesystem::path scratchFolder(std::string_view name) {
    static const std::filesystem::path root = std::filesystem::temp_directory_path() /
                                              ("libfloor-fuzz-" + std::to_string(::getpid()));
    const std::filesystem::path folder = root / name;
    std::filesystem::remove_all(folder);
    std::filesystem::create_directories(folder);
    return folder;
}

inline void writeFile(const std::filesystem::path& path, std::string_view bytes) {
    std::ofstream out(path, std::ios::binary);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    require(static_cast<bool>(out));
}

// The promises of every importer: each diagnostic names a code and says something; the building
// is set exactly when there is no error; and what it imported, saved as a floorplan, reads back
// without an error (mapcompiler import writes it so).
inline void checkImport(const ImportResult& result) {
    requireNamed(result.diagnostics);
    require(result.building.has_value() == !hasErrors(result.diagnostics));
    if (!result.building) return;
    const LoadResult reread = parseFloorplan(serializeFloorplan(*result.building));
    require(reread.building.has_value() && !hasErrors(reread.diagnostics));
}

}  // namespace libfloor::fuzz
