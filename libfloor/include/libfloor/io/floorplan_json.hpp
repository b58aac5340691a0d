// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The source format *.floorplan.json (docs/floorplan-format.md, schemas/floorplan.schema.json).

#include <libfloor/diagnostics.hpp>
#include <libfloor/model/building.hpp>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace libfloor {

inline constexpr int kFloorplanFormatVersion = 1;

struct LoadResult {
    std::optional<Building> building;   // set when the document could be read (it may still have warnings)
    std::vector<Diagnostic> diagnostics;
};

// Parses a document. Malformed JSON gives a "json-syntax" error with line and column; a shape
// that breaks the schema gives "schema" errors naming the JSON pointer (and the element id when
// the broken value sits inside an element that has one). Never throws.
LoadResult parseFloorplan(std::string_view text);

// Reads and parses a file; an unreadable file gives an "io" error.
LoadResult loadFloorplan(const std::string& path);

// The canonical text of a building: two-space indentation, keys in a fixed order, numbers in
// the shortest form that reads back to the same double, a final newline. Saving what was loaded
// from a canonical file gives the same bytes.
std::string serializeFloorplan(const Building& building);

// Writes atomically: a temporary file beside the target, flushed, then renamed over it.
// Returns false and sets `error` when the file could not be written; the old file stays intact.
bool saveFloorplan(const Building& building, const std::string& path, std::string* error = nullptr);

// Documents of an older format version are migrated step by step to the current one before
// they are read (see src/io/migrations.*); documents of a newer version are refused with an
// "unsupported-version" error that says which version this build reads.

}  // namespace libfloor
