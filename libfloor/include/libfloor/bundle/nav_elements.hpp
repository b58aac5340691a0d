// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The navigation mesh's element table as the bundle stores it: for each of the mesh's element
// ids, what it is in the building (kind, door width, access, one-way escalator direction).

#include <libfloor/model/building.hpp>
#include <libfloor/nav/nav_mesh.hpp>

#include <libfloor_rt/map_bundle.hpp>

#include <vector>

namespace libfloor {

// Index = NavTriangle::element; ids the building does not know come back as NavElementKind::Other.
std::vector<rt::NavElement> navElementsOf(const Building& building, const NavMesh& mesh);

}  // namespace libfloor
