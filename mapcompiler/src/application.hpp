// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "command.hpp"

namespace libfloor::cli {

// The whole command line: parses `argv`, runs the chosen subcommand and maps every failure to
// an exit code (see exit_code.hpp). Never throws.
int runMapcompiler(int argc, const char* const* argv, Streams& streams);

}  // namespace libfloor::cli
