// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Paths inside a floorplan (background images) are relative to the floorplan's directory, so a
// command that writes a floorplan somewhere else must rewrite them to keep them pointing at the
// same files. Purely lexical: no file is touched, symbolic links are not resolved.

#include <libfloor/model/building.hpp>

#include <filesystem>
#include <string>

namespace libfloor::cli {

// The directory that the paths inside a floorplan file are relative to (absolute, normalized).
std::filesystem::path directoryOf(const std::string& file);

// `path` (absolute, or relative to `fromDirectory`) as seen from `toDirectory`: relative when
// both share a root, else absolute; always with '/' separators.
std::string relocatePath(const std::string& path, const std::filesystem::path& fromDirectory,
                         const std::filesystem::path& toDirectory);

// Rewrites the relative background paths of a building read from `fromFile` for writing it to
// `toFile`. Nothing changes when both files sit in the same directory, nor for absolute paths.
void relocateBackgrounds(Building& building, const std::string& fromFile, const std::string& toFile);

}  // namespace libfloor::cli
