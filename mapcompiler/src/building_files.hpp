// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Reading and writing floorplans for the commands that produce files: their diagnostics go to
// stderr, and any error stops the command (CommandFailure) before a file is written.

#include <libfloor/diagnostics.hpp>
#include <libfloor/model/building.hpp>

#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace libfloor::cli {

// Prints `diagnostics` to `err` (named after `fileName`) and throws CommandFailure with the
// matching exit code when there is an error or no building.
Building requireBuilding(std::optional<Building> building, const std::vector<Diagnostic>& diagnostics,
                         const std::string& fileName, std::ostream& err);

// loadFloorplan() followed by requireBuilding().
Building loadBuildingOrFail(const std::string& path, std::ostream& err);

// Writes atomically; throws CommandFailure(IoError) naming the file when it cannot be written.
void saveBuildingOrFail(const Building& building, const std::string& path);

}  // namespace libfloor::cli
