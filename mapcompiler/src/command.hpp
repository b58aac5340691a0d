// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// One subcommand of mapcompiler, in osmium-tool's shape: declare() puts the subcommand and its
// options on the parser, setup() checks the parsed arguments without touching any file (throws
// UsageError), run() does the work and returns the exit code (or throws CommandFailure).

#include "exit_code.hpp"

#include <ostream>

namespace CLI {
class App;
}

namespace libfloor::cli {

// Where a command prints: data and --json reports on `out`, diagnostics and progress on `err`.
struct Streams {
    std::ostream& out;
    std::ostream& err;
};

class Command {
public:
    Command() = default;
    Command(const Command&) = delete;
    Command& operator=(const Command&) = delete;
    virtual ~Command() = default;

    // Adds the subcommand to `parent` and returns it; parsed values land in the command's members.
    virtual CLI::App* declare(CLI::App& parent) = 0;
    virtual void setup() {}
    virtual ExitCode run(Streams& streams) = 0;
};

}  // namespace libfloor::cli
