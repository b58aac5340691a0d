// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "command.hpp"

#include <memory>
#include <vector>

namespace CLI {
class App;
}

namespace libfloor::cli {

// A declared subcommand: the parser node it owns and the command that runs when it was chosen.
struct DeclaredCommand {
    CLI::App* app = nullptr;
    std::unique_ptr<Command> command;
};

// Declares every subcommand on `root`, in the order `mapcompiler --help` lists them.
std::vector<DeclaredCommand> declareCommands(CLI::App& root);

// One factory per subcommand (each defined in its command_<verb>.cpp).
std::unique_ptr<Command> makeValidateCommand();
std::unique_ptr<Command> makeInfoCommand();
std::unique_ptr<Command> makeFormatCommand();
std::unique_ptr<Command> makeImportIlcCommand();
std::unique_ptr<Command> makeImportIlcWalksCommand();
std::unique_ptr<Command> makeImportGeoJsonCommand();
std::unique_ptr<Command> makeImportOsmCommand();
std::unique_ptr<Command> makeImportIndoorGmlCommand();
std::unique_ptr<Command> makeImportDxfCommand();
std::unique_ptr<Command> makeGenerateCommand();
std::unique_ptr<Command> makeSurveyCommand();
std::unique_ptr<Command> makeFitWifiCommand();
std::unique_ptr<Command> makeExportCommand();
std::unique_ptr<Command> makeBuildCommand();
std::unique_ptr<Command> makePlanCommand();

}  // namespace libfloor::cli
