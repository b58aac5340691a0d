// SPDX-License-Identifier: Apache-2.0
// The subcommands of floor-localize: one line each, naming the function (in its own .cpp) that
// adds the subcommand to the app: void name(CLI::App& app).
FLOOR_LOCALIZE_COMMAND(addPdrCommand)
FLOOR_LOCALIZE_COMMAND(addSimulateCommand)
FLOOR_LOCALIZE_COMMAND(addReplayCommand)
FLOOR_LOCALIZE_COMMAND(addInfoCommand)
FLOOR_LOCALIZE_COMMAND(addRouteCommand)
FLOOR_LOCALIZE_COMMAND(addEvaluateCommand)
