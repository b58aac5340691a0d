// SPDX-License-Identifier: GPL-3.0-or-later
#include "application.hpp"

#include "command_error.hpp"
#include "commands.hpp"

#include <libfloor/io/floorplan_json.hpp>

#include <CLI/CLI.hpp>

#include <new>
#include <string>

namespace libfloor::cli {

namespace {

const char* const kExitCodeTable =
    "Exit codes:\n"
    "  0  success\n"
    "  1  invalid input (the diagnostics were printed)\n"
    "  2  usage error\n"
    "  3  I/O error (a file could not be read or written)\n"
    "  4  unsupported format version (the file is newer than this build)\n"
    "  5  internal error (a bug: please report it)\n"
    "  6  --timeout or --max-memory reached (the message names the stage; nothing was written)\n";

std::string versionText() {
    return std::string("mapcompiler ") + FLOOR_VERSION + " (floorplan format version " +
           std::to_string(kFloorplanFormatVersion) + ")";
}

ExitCode runChosenCommand(const std::vector<DeclaredCommand>& commands, Streams& streams) {
    for (const DeclaredCommand& declared : commands) {
        if (!declared.app->parsed()) continue;
        declared.command->setup();
        return declared.command->run(streams);
    }
    // require_subcommand() makes this unreachable; say so rather than succeed silently.
    throw UsageError("no subcommand given");
}

// CLI11 reports an unknown command as a missing one; name it instead.
void rejectUnknownCommand(const CLI::App& app, int argc, const char* const* argv) {
    if (argc < 2 || argv[1][0] == '-') return;
    const std::string given = argv[1];
    std::string known;
    for (const CLI::App* subcommand : app.get_subcommands([](const CLI::App*) { return true; })) {
        if (subcommand->get_name() == given) return;
        known += (known.empty() ? "" : ", ") + subcommand->get_name();
    }
    throw UsageError("unknown command '" + given + "' (the commands are " + known + ")");
}

}  // namespace

int runMapcompiler(int argc, const char* const* argv, Streams& streams) {
    CLI::App app{"Compiles and checks floorplans for smartphone indoor localization.", "mapcompiler"};
    app.set_version_flag("--version", versionText());
    app.require_subcommand(1);
    app.footer(kExitCodeTable);

    try {
        const std::vector<DeclaredCommand> commands = declareCommands(app);
        rejectUnknownCommand(app, argc, argv);
        try {
            app.parse(argc, argv);
        } catch (const CLI::ParseError& error) {
            const int code = app.exit(error, streams.out, streams.err);
            return code == 0 ? toInt(ExitCode::Ok) : toInt(ExitCode::UsageError);
        }
        return toInt(runChosenCommand(commands, streams));
    } catch (const UsageError& error) {
        streams.err << "mapcompiler: " << error.what() << "\nRun with --help for more information.\n";
        return toInt(ExitCode::UsageError);
    } catch (const CommandFailure& failure) {
        if (*failure.what() != '\0') streams.err << "mapcompiler: " << failure.what() << '\n';
        return toInt(failure.code());
    } catch (const std::bad_alloc&) {
        streams.err << "mapcompiler: internal error: out of memory\n";
        return toInt(ExitCode::InternalError);
    } catch (const std::exception& error) {
        streams.err << "mapcompiler: internal error: " << error.what() << " (please report this)\n";
        return toInt(ExitCode::InternalError);
    } catch (...) {
        streams.err << "mapcompiler: internal error: unknown exception (please report this)\n";
        return toInt(ExitCode::InternalError);
    }
}

}  // namespace libfloor::cli
