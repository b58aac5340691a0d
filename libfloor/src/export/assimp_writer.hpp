// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Hands an ExportScene to assimp's exporters and collects the files they write in memory, so
// that the caller decides how they reach the disk (atomically) and nothing is half-written.

#include "export_scene.hpp"

#include <optional>
#include <string>
#include <vector>

namespace libfloor {

struct WrittenFile {
    std::string path;   // as assimp named it, derived from the requested path
    std::string bytes;
};

// `formatId` is an assimp exporter id ("glb2", "gltf2", "obj"). The main file comes first.
std::optional<std::vector<WrittenFile>> writeWithAssimp(const ExportScene& scene,
                                                        const std::string& formatId,
                                                        const std::string& path, std::string* error);

}  // namespace libfloor
