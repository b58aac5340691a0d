// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The navigation grid as one bundle chunk payload, laid out as libfloor_rt/nav_grid.hpp
// describes (little-endian whatever the host), for rt::parseNavGrid to use in place.

#include <libfloor/nav/nav_grid.hpp>

#include <cstddef>
#include <vector>

namespace libfloor {

inline constexpr char kNavGridChunkId[5] = "NGRD";

std::vector<std::byte> navGridPayload(const NavGrid& grid);

// Bytes navGridPayload writes, without writing them.
std::size_t navGridPayloadSize(const NavGrid& grid);

}  // namespace libfloor
