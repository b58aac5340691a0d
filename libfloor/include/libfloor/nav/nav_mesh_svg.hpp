// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// A picture of one floor of the navigation mesh: triangles filled by surface class, edges thin,
// elevator cabins outlined and labelled with the floors they link. Stairs are drawn with the
// floor they start on. Returns an SVG document (empty document for an unknown floor).

#include <libfloor/nav/nav_mesh.hpp>

#include <string>

namespace libfloor {

std::string renderNavMeshSvg(const NavMesh& mesh, const std::string& floorId, double pixelsPerMetre = 25.0);

}  // namespace libfloor
