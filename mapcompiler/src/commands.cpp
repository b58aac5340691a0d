// SPDX-License-Identifier: GPL-3.0-or-later
#include "commands.hpp"

#include <CLI/CLI.hpp>

namespace libfloor::cli {

namespace {

DeclaredCommand declareOn(CLI::App& parent, std::unique_ptr<Command> command) {
    CLI::App* app = command->declare(parent);
    return {app, std::move(command)};
}

}  // namespace

std::vector<DeclaredCommand> declareCommands(CLI::App& root) {
    std::vector<DeclaredCommand> commands;
    commands.push_back(declareOn(root, makeValidateCommand()));
    commands.push_back(declareOn(root, makeInfoCommand()));
    commands.push_back(declareOn(root, makeFormatCommand()));

    // `import` only groups the importers, one per source layout.
    CLI::App* import = root.add_subcommand("import", "Create or extend a floorplan from another data layout");
    import->require_subcommand(1);
    commands.push_back(declareOn(*import, makeImportIlcCommand()));
    commands.push_back(declareOn(*import, makeImportIlcWalksCommand()));
    commands.push_back(declareOn(*import, makeImportGeoJsonCommand()));
    commands.push_back(declareOn(*import, makeImportOsmCommand()));
    commands.push_back(declareOn(*import, makeImportIndoorGmlCommand()));
    commands.push_back(declareOn(*import, makeImportDxfCommand()));

    commands.push_back(declareOn(root, makeGenerateCommand()));
    commands.push_back(declareOn(root, makeSurveyCommand()));
    commands.push_back(declareOn(root, makeFitWifiCommand()));
    commands.push_back(declareOn(root, makeExportCommand()));
    commands.push_back(declareOn(root, makeBuildCommand()));
    commands.push_back(declareOn(root, makePlanCommand()));
    return commands;
}

}  // namespace libfloor::cli
