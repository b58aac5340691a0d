// SPDX-License-Identifier: GPL-3.0-or-later
// `mapcompiler info FILE [--json]`: what a floorplan holds. The report is built as sections
// ("building" now; mesh, grid and bundle statistics join as the compiler grows), each printed
// for people or as one JSON object.
#include "building_files.hpp"
#include "building_summary.hpp"
#include "commands.hpp"
#include "output.hpp"

#include <CLI/CLI.hpp>

namespace libfloor::cli {

namespace {

class InfoCommand : public Command {
public:
    CLI::App* declare(CLI::App& parent) override {
        CLI::App* app = parent.add_subcommand("info", "Show what a floorplan holds, floor by floor");
        app->add_option("file", m_file, "The *.floorplan.json to describe")->required();
        app->add_flag("--json", m_json, "Print one JSON object instead of text");
        return app;
    }

    ExitCode run(Streams& streams) override {
        // Load warnings are not this command's data: they go to stderr like any diagnostics.
        const Building building = loadBuildingOrFail(m_file, streams.err);
        const BuildingSummary summary = summarizeBuilding(building);
        if (m_json) {
            nlohmann::ordered_json report;
            report["file"] = m_file;
            report["kind"] = "floorplan";
            report["building"] = toJson(summary);
            printJson(streams.out, report);
        } else {
            streams.out << "file: " << m_file << '\n';
            streams.out << "kind: floorplan\n";
            printSummary(streams.out, summary);
        }
        return ExitCode::Ok;
    }

private:
    std::string m_file;
    bool m_json = false;
};

}  // namespace

std::unique_ptr<Command> makeInfoCommand() { return std::make_unique<InfoCommand>(); }

}  // namespace libfloor::cli
