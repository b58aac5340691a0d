// SPDX-License-Identifier: GPL-3.0-or-later
#include <libfloor/io/floorplan_json.hpp>

#include "io/floorplan_reader.hpp"

#include <libfloor/io/atomic_file.hpp>

namespace libfloor {

LoadResult parseFloorplan(std::string_view text) {
    return parseFloorplanWithMigrations(text, shippedMigrations());
}

LoadResult loadFloorplan(const std::string& path) {
    std::string error;
    const std::optional<std::string> text = readFile(path, &error);
    if (!text) {
        LoadResult result;
        Diagnostic d;
        d.code = "io";
        d.message = error;
        d.hint = "check that the file exists and is readable";
        result.diagnostics.push_back(std::move(d));
        return result;
    }
    return parseFloorplan(*text);
}

bool saveFloorplan(const Building& building, const std::string& path, std::string* error) {
    try {
        return writeFileAtomically(path, serializeFloorplan(building), error);
    } catch (const std::exception& exception) {  // std::bad_alloc: the old file stays as it was
        if (error) *error = "cannot save '" + path + "': " + exception.what();
        return false;
    }
}

}  // namespace libfloor
