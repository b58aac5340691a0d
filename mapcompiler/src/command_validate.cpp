// SPDX-License-Identifier: GPL-3.0-or-later
// `mapcompiler validate FILE [--json]`: the diagnostics are this command's data, so they go to
// stdout, one line each and a summary, or as one JSON report.
#include "commands.hpp"
#include "output.hpp"

#include <libfloor/io/floorplan_json.hpp>
#include <libfloor/validate/input_limits.hpp>
#include <libfloor/validate/validate.hpp>

#include <CLI/CLI.hpp>

#include <nlohmann/json.hpp>

namespace libfloor::cli {

namespace {

class ValidateCommand : public Command {
public:
    CLI::App* declare(CLI::App& parent) override {
        CLI::App* app = parent.add_subcommand("validate", "Check a floorplan and list everything wrong with it");
        app->add_option("file", m_file, "The *.floorplan.json to check")->required();
        app->add_flag("--json", m_json, "Print one JSON report instead of one line per diagnostic");
        return app;
    }

    ExitCode run(Streams& streams) override {
        LoadResult loaded = loadFloorplan(m_file);
        std::vector<Diagnostic> diagnostics = std::move(loaded.diagnostics);
        if (loaded.building) {
            std::vector<Diagnostic> found = validateBuilding(*loaded.building);
            diagnostics.insert(diagnostics.end(), found.begin(), found.end());
            // What the build would refuse up front (docs/limits.md), counted only on a building without errors.
            if (!hasErrors(found)) {
                const std::vector<Diagnostic> limits = checkInputLimits(*loaded.building);
                diagnostics.insert(diagnostics.end(), limits.begin(), limits.end());
            }
        }
        const ExitCode code = exitCodeFor(diagnostics);
        // A document that could not be read at all is never valid, even without an error listed.
        const bool valid = code == ExitCode::Ok && loaded.building.has_value();
        const int errors = countSeverity(diagnostics, Severity::Error);
        const int warnings = countSeverity(diagnostics, Severity::Warning);

        if (m_json) {
            nlohmann::ordered_json report;
            report["file"] = m_file;
            report["valid"] = valid;
            report["errors"] = errors;
            report["warnings"] = warnings;
            report["diagnostics"] = nlohmann::ordered_json::array();
            for (const Diagnostic& diagnostic : diagnostics) report["diagnostics"].push_back(diagnosticToJson(diagnostic));
            printJson(streams.out, report);
        } else {
            printDiagnostics(streams.out, diagnostics, m_file);
            streams.out << m_file << ": " << (valid ? "valid" : "invalid") << " (" << describeCounts(errors, warnings)
                        << ")\n";
        }
        if (!valid && code == ExitCode::Ok) return ExitCode::InvalidInput;
        return code;
    }

private:
    std::string m_file;
    bool m_json = false;
};

}  // namespace

std::unique_ptr<Command> makeValidateCommand() { return std::make_unique<ValidateCommand>(); }

}  // namespace libfloor::cli
