// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// JSON document -> Building, collecting every schema error instead of stopping at the first.

#include "io/json_document.hpp"
#include "io/migrations.hpp"

#include <libfloor/io/floorplan_json.hpp>

#include <string_view>

namespace libfloor {

// parseFloorplan with an explicit migration table (tests register steps of their own).
LoadResult parseFloorplanWithMigrations(std::string_view text, const MigrationTable& migrations);

// Reads a document that is already at kFloorplanFormatVersion. No Building when there are errors.
LoadResult readFloorplanDocument(const JsonDocument& document);

}  // namespace libfloor
