// SPDX-License-Identifier: Apache-2.0
#pragma once

// Output helpers shared by the floor-localize subcommands.

#include "exit_code.hpp"

#include <libfloor_rt/bundle_reader.hpp>
#include <libfloor_rt/localizer/localizer_config.hpp>
#include <libfloor_rt/map_bundle.hpp>

#include <string>
#include <string_view>
#include <vector>

namespace libfloor::rt::tool {

// Writes `text` to a temporary file beside `path` (a name unique to this process and call,
// created exclusively), syncs it to disk, renames it over the target and syncs the directory:
// a reader, or the file after a crash, is either the old file or the whole new one, and a
// replaced file keeps its permissions. On failure the old file is untouched, no temporary file
// stays behind, and `error` names the path and the system's reason.
bool saveAtomically(const std::string& path, std::string_view text, std::string& error);

// `s` as a JSON string literal, quotes included.
std::string jsonString(std::string_view s);

// Reads and opens the bundle at `path` into `file` and `bundle`; on failure prints why on stderr,
// prefixed with the command's name `me`, and returns the exit code for it.
ExitCode openBundle(const char* me, const std::string& path, BundleFile& file, MapBundle& bundle);

// The sensors and stages `--disable` can leave out, and turning them off in `config`.
const std::vector<std::string>& disableChoices();
inline constexpr const char* kDisableHelp =
    "Leave sensors or stages out: compass, activity, barometer, wifi, ble, gps, recovery, rotation-vector, wifi-start, rssi-offset, floor-evidence";
void applyDisable(const std::vector<std::string>& disabled, LocalizerConfig& config);

}  // namespace libfloor::rt::tool
