// SPDX-License-Identifier: GPL-3.0-or-later
// `mapcompiler import ilc-walks BUILDING WALK... -o OUT`: adds the survey walks of the Indoor
// Location Competition layout to a floorplan (libfloor::importIlcWalks).
#include "building_files.hpp"
#include "command_error.hpp"
#include "commands.hpp"
#include "output.hpp"
#include "relative_paths.hpp"

#include <libfloor/import/ilc_import.hpp>

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace libfloor::cli {

namespace {

namespace fs = std::filesystem;

constexpr double kMaxPhoneHeight = 3.0;

// A directory stands for its *.txt files, sorted by name so that runs are reproducible.
std::vector<std::string> expandWalkFiles(const std::vector<std::string>& walks) {
    std::vector<std::string> files;
    for (const std::string& walk : walks) {
        std::error_code error;
        const fs::file_status status = fs::status(walk, error);
        if (error || !fs::exists(status)) throw CommandFailure(ExitCode::IoError, "cannot read " + walk + ": no such file or directory");
        if (!fs::is_directory(status)) {
            files.push_back(walk);
            continue;
        }
        std::vector<std::string> found;
        for (fs::directory_iterator it(walk, error), end; !error && it != end; it.increment(error)) {
            std::error_code entryError;
            if (it->path().extension() == ".txt" && it->is_regular_file(entryError)) found.push_back(it->path().string());
        }
        if (error) throw CommandFailure(ExitCode::IoError, "cannot list " + walk + ": " + error.message());
        if (found.empty()) throw CommandFailure(ExitCode::InvalidInput, walk + ": the directory holds no *.txt walk files");
        std::sort(found.begin(), found.end());
        files.insert(files.end(), found.begin(), found.end());
    }
    return files;
}

class ImportIlcWalksCommand : public Command {
public:
    CLI::App* declare(CLI::App& parent) override {
        CLI::App* app = parent.add_subcommand("ilc-walks", "Add survey walks (path_data_files/*.txt) to a floorplan");
        app->add_option("building", m_buildingFile, "The *.floorplan.json the walks belong to")->required();
        app->add_option("walks", m_walks, "Walk files, or directories of *.txt walk files")->required();
        app->add_option("-o,--output", m_output, "The *.floorplan.json to write (may be BUILDING)")->required();
        app->add_option("--phone-height", m_options.phoneHeight, "Height of the phone above the floor, metres")
            ->capture_default_str();
        app->add_flag("--readings-at-last-seen", m_options.readingsAtLastSeen,
                      "Place every Wi-Fi reading at its own last-seen time and drop cached copies (default: at its scan's time)");
        app->add_option("--max-reading-age", m_options.maxReadingAgeMs,
                        "Drop a reading last heard more than this many ms before its scan (a cached copy); 0 keeps all")
            ->capture_default_str();
        return app;
    }

    void setup() override {
        const double height = m_options.phoneHeight;
        if (!std::isfinite(height) || height < 0.0 || height > kMaxPhoneHeight) {
            throw UsageError("import ilc-walks: --phone-height must be between 0 and " + formatNumber(kMaxPhoneHeight) +
                             " m, not " + formatNumber(height));
        }
        if (m_options.maxReadingAgeMs < 0)
            throw UsageError("import ilc-walks: --max-reading-age must be 0 (keep all) or a positive number of ms, not " +
                             std::to_string(m_options.maxReadingAgeMs));
    }

    ExitCode run(Streams& streams) override {
        Building building = loadBuildingOrFail(m_buildingFile, streams.err);
        // One file at a time, so that each diagnostic is reported against the walk file it is
        // about; every file is read before failing, so that all problems show up in one run.
        ExitCode worst = ExitCode::Ok;
        for (const std::string& walkFile : expandWalkFiles(m_walks)) {
            ImportResult imported = importIlcWalks(std::move(building), {walkFile}, m_options);
            printDiagnostics(streams.err, imported.diagnostics, walkFile);
            // The codes are ordered by how specific they are: 4 before 3 before 1.
            worst = std::max(worst, exitCodeFor(imported.diagnostics));
            if (!imported.building) throw CommandFailure(ExitCode::InternalError, walkFile + ": the walk importer lost the building");
            building = std::move(*imported.building);
        }
        if (worst != ExitCode::Ok) throw CommandFailure(worst, "");
        relocateBackgrounds(building, m_buildingFile, m_output);
        saveBuildingOrFail(building, m_output);
        return ExitCode::Ok;
    }

private:
    std::string m_buildingFile;
    std::vector<std::string> m_walks;
    std::string m_output;
    IlcWalkOptions m_options;
};

}  // namespace

std::unique_ptr<Command> makeImportIlcWalksCommand() { return std::make_unique<ImportIlcWalksCommand>(); }

}  // namespace libfloor::cli
