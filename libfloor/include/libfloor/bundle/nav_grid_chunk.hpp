// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The NGRD payload: the navigation grid laid out as libfloor_rt/nav_grid.hpp describes
// (little-endian whatever the host), for rt::parseNavGrid to use in place.

#include <libfloor/nav/nav_grid.hpp>

#include <cstddef>
#include <vector>

namespace libfloor {

// navGridPayloadSize(grid) bytes (libfloor/nav/nav_grid_stats.hpp).
std::vector<std::byte> navGridChunk(const NavGrid& grid);

}  // namespace libfloor
