// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// `mapcompiler info` on a map bundle: the container's chunks and what the runtime decodes from
// them (counts, build parameters), read through libfloor::rt::MapBundle like a phone would.

#include "command.hpp"

#include <string>

namespace libfloor::cli {

// Whether the file starts with the bundle magic (FLOORBND); false when it cannot be read.
bool isBundleFile(const std::string& path);

// Prints the report on streams.out; a damaged bundle throws CommandFailure naming the status
// and the chunk at fault (exit 1; 4 for a newer format version, 3 when unreadable).
ExitCode describeBundle(const std::string& path, bool json, Streams& streams);

}  // namespace libfloor::cli
