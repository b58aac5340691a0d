// SPDX-License-Identifier: GPL-3.0-or-later
#include "relative_paths.hpp"

namespace libfloor::cli {

namespace fs = std::filesystem;

fs::path directoryOf(const std::string& file) {
    return fs::absolute(fs::path(file)).lexically_normal().parent_path();
}

std::string relocatePath(const std::string& path, const fs::path& fromDirectory, const fs::path& toDirectory) {
    const fs::path given(path);
    const fs::path target = (given.is_absolute() ? given : fs::absolute(fromDirectory) / given).lexically_normal();
    const fs::path relative = target.lexically_relative(fs::absolute(toDirectory).lexically_normal());
    return (relative.empty() ? target : relative).generic_string();
}

void relocateBackgrounds(Building& building, const std::string& fromFile, const std::string& toFile) {
    const fs::path fromDirectory = directoryOf(fromFile);
    const fs::path toDirectory = directoryOf(toFile);
    if (fromDirectory == toDirectory) return;
    for (Floor& floor : building.floors) {
        if (!floor.background || floor.background->path.empty()) continue;
        if (fs::path(floor.background->path).is_absolute()) continue;
        floor.background->path = relocatePath(floor.background->path, fromDirectory, toDirectory);
    }
}

}  // namespace libfloor::cli
