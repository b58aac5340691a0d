// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The exit codes of mapcompiler. Append-only: scripts depend on these numbers
// (docs/mapcompiler.md and `mapcompiler --help` list them).

namespace libfloor::cli {

enum class ExitCode : int {
    Ok = 0,
    InvalidInput = 1,        // the input has errors; the diagnostics were printed
    UsageError = 2,          // bad command line
    IoError = 3,             // a file could not be read or written
    UnsupportedVersion = 4,  // the file is of a newer format version than this build reads
    InternalError = 5,       // a bug: please report it
    LimitReached = 6,        // --timeout or --max-memory stopped the command; nothing was written
};

inline int toInt(ExitCode code) { return static_cast<int>(code); }

}  // namespace libfloor::cli
