// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// A picture of one floor of the navigation mesh: triangles filled by surface class, edges thin,
// boundary edges bold, elevator cabins outlined and labelled with the floors they link, and a
// caption with the triangle count and a legend of the classes shown. Stairs are drawn with the
// floor they start on; where they arrive on this floor they are drawn faint underneath. Returns
// an SVG document (empty document for an unknown floor).

#include <libfloor/nav/nav_mesh.hpp>

#include <string>

namespace libfloor {

std::string renderNavMeshSvg(const NavMesh& mesh, const std::string& floorId, double pixelsPerMetre = 25.0);

}  // namespace libfloor
