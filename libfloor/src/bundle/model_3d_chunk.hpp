// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <libfloor/diagnostics.hpp>
#include <libfloor/geometry/building_geometry.hpp>
#include <libfloor/model/building.hpp>

#include <cstddef>
#include <vector>

namespace libfloor {

// The GLB3 payload: the 3D building as binary glTF, as `mapcompiler export --format glb` writes
// it, from the build's `geometry`. Empty with an error diagnostic when the mesh cannot be written.
std::vector<std::byte> model3dChunk(const Building& building, const BuildingGeometry& geometry,
                                    std::vector<Diagnostic>& diagnostics);

}  // namespace libfloor
