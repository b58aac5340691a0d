// SPDX-License-Identifier: GPL-3.0-or-later
#include "building_files.hpp"

#include "command_error.hpp"
#include "output.hpp"

#include <libfloor/io/floorplan_json.hpp>

namespace libfloor::cli {

Building requireBuilding(std::optional<Building> building, const std::vector<Diagnostic>& diagnostics,
                         const std::string& fileName, std::ostream& err) {
    printDiagnostics(err, diagnostics, fileName);
    const ExitCode code = exitCodeFor(diagnostics);
    if (code != ExitCode::Ok) throw CommandFailure(code, "");
    if (!building) throw CommandFailure(ExitCode::InvalidInput, fileName + ": no building could be read");
    return std::move(*building);
}

Building loadBuildingOrFail(const std::string& path, std::ostream& err) {
    LoadResult loaded = loadFloorplan(path);
    return requireBuilding(std::move(loaded.building), loaded.diagnostics, path, err);
}

void saveBuildingOrFail(const Building& building, const std::string& path) {
    std::string error;
    if (!saveFloorplan(building, path, &error)) {
        throw CommandFailure(ExitCode::IoError, "cannot write " + path + (error.empty() ? "" : ": " + error));
    }
}

}  // namespace libfloor::cli
