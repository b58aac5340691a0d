// SPDX-License-Identifier: GPL-3.0-or-later
// `mapcompiler info FILE [--json]`: what a floorplan holds. The report is built as sections
// ("building" now; mesh, grid and bundle statistics join as the compiler grows), each printed
// for people or as one JSON object.
#include "building_files.hpp"
#include "building_summary.hpp"
#include "bundle_summary.hpp"
#include "command_error.hpp"
#include "commands.hpp"
#include "navigation_summary.hpp"
#include "output.hpp"
#include "resource_limits.hpp"

#include <libfloor/io/atomic_file.hpp>
#include <libfloor/validate/input_limits.hpp>

#include <CLI/CLI.hpp>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <new>
#include <optional>

namespace libfloor::cli {

namespace {

class InfoCommand : public Command {
public:
    CLI::App* declare(CLI::App& parent) override {
        CLI::App* app = parent.add_subcommand("info", "Show what a floorplan (floor by floor) or a map bundle (chunk by chunk) holds");
        app->add_option("file", m_file, "The *.floorplan.json or *.floorbundle to describe")->required();
        app->add_flag("--json", m_json, "Print one JSON object instead of text");
        app->add_flag("--nav", m_nav, "Also build the walkable surface, navigation mesh and grid and print their sizes");
        app->add_option("--clearance", m_navigation.surface.clearance, "With --nav: distance kept from walls, metres")
            ->capture_default_str();
        app->add_option("--max-edge", m_navigation.mesh.maxEdgeLength, "With --nav: longest mesh edge, metres")
            ->capture_default_str();
        app->add_option("--grid-spacing", m_navigation.grid.spacing, "With --nav: grid spacing gs, metres")
            ->capture_default_str();
        app->add_option("--nav-svg", m_pictureDirectory,
                        "With --nav: write nav-mesh-<floor>.svg and nav-grid-<floor>.svg pictures into this existing directory");
        addResourceLimitOptions(*app, m_limits);
        return app;
    }

    void setup() override {
        if (!(m_navigation.surface.clearance >= 0.0 && m_navigation.surface.clearance <= 2.0))
            throw UsageError("info: --clearance must be between 0 and 2 m");
        if (!(m_navigation.mesh.maxEdgeLength >= 0.2 && m_navigation.mesh.maxEdgeLength <= 100.0))
            throw UsageError("info: --max-edge must be between 0.2 and 100 m");
        if (!(m_navigation.grid.spacing >= 0.01 && m_navigation.grid.spacing <= 5.0))
            throw UsageError("info: --grid-spacing must be between 0.01 and 5 m");
        if (!m_pictureDirectory.empty() && !m_nav) throw UsageError("info: --nav-svg needs --nav");
        if (!m_pictureDirectory.empty() && !std::filesystem::is_directory(m_pictureDirectory))
            throw UsageError("info: --nav-svg: '" + m_pictureDirectory + "' is not a directory");
        m_navigation.pictures = !m_pictureDirectory.empty();
        checkResourceLimits(m_limits, "info");
        if ((m_limits.timeoutSeconds > 0.0 || m_limits.maxMemoryMib > 0.0) && !m_nav)
            throw UsageError("info: --timeout and --max-memory need --nav");
    }

    ExitCode run(Streams& streams) override {
        if (isBundleFile(m_file)) return describeBundle(m_file, m_json, streams);
        // Load warnings are not this command's data: they go to stderr like any diagnostics.
        const Building building = loadBuildingOrFail(m_file, streams.err);
        const BuildingSummary summary = summarizeBuilding(building);
        std::optional<NavigationSummary> navigation;
        if (m_nav) {
            // The navigation stages are the build's first ones: they refuse what the build refuses (docs/limits.md).
            if (const std::vector<Diagnostic> refused = checkInputLimits(building, {}, m_navigation.mesh.maxEdgeLength); hasErrors(refused)) {
                printDiagnostics(streams.err, refused, m_file);
                return ExitCode::InvalidInput;
            }
            navigation = guardedNavigation(building, streams);
            printDiagnostics(streams.err, navigation->diagnostics, m_file);
            for (const NavigationPicture& picture : navigation->pictures) {
                const std::string path = (std::filesystem::path(m_pictureDirectory) / picture.fileName).string();
                std::string error;
                if (!writeFileAtomically(path, picture.svg, &error)) throw CommandFailure(ExitCode::IoError, "info: " + error);
            }
        }
        if (m_json) {
            nlohmann::ordered_json report;
            report["file"] = m_file;
            report["kind"] = "floorplan";
            report["building"] = toJson(summary);
            if (navigation) report["navigation"] = toJson(*navigation);
            printJson(streams.out, report);
        } else {
            streams.out << "file: " << m_file << '\n';
            streams.out << "kind: floorplan\n";
            printSummary(streams.out, summary);
            if (navigation) printNavigation(streams.out, *navigation);
        }
        return ExitCode::Ok;
    }

private:
    // The walkable surface, mesh and grid under --timeout and --max-memory; what follows only
    // prints and writes what they made.
    NavigationSummary guardedNavigation(const Building& building, Streams& streams) const {
        return runWithinLimits(m_limits, "info", "nothing written", streams.err, [&](ResourceGuard& guard) {
            guard.enterStage("navigation (walkable surface, mesh, grid)");
            return summarizeNavigation(building, m_navigation);
        });
    }

    std::string m_file;
    bool m_json = false;
    bool m_nav = false;
    NavigationOptions m_navigation;
    std::string m_pictureDirectory;
    ResourceLimits m_limits;
};

}  // namespace

std::unique_ptr<Command> makeInfoCommand() { return std::make_unique<InfoCommand>(); }

}  // namespace libfloor::cli
