// SPDX-License-Identifier: Apache-2.0
// floor-localize: localization tools on recorded sensor logs (docs/floor-localize.md).

#include <CLI/CLI.hpp>

#define FLOOR_LOCALIZE_COMMAND(name) void name(CLI::App& app);
#include "commands.inc"
#undef FLOOR_LOCALIZE_COMMAND

int main(int argc, char** argv) {
    CLI::App app{"floor-localize: localization on recorded smartphone sensor logs"};
    app.require_subcommand(1);
#define FLOOR_LOCALIZE_COMMAND(name) name(app);
#include "commands.inc"
#undef FLOOR_LOCALIZE_COMMAND
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    }
    return 0;
}
