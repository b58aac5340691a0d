// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <libfloor/model/building.hpp>

#include <string>

namespace libfloor::test {

// A building in which every field of every struct differs from its default, so a field the
// reader or writer forgets makes a round trip fail.
Building makeFullBuilding();

// The smallest valid document text.
inline constexpr const char* kMinimalDocument = "{\"formatVersion\": 1, \"id\": \"b\"}";

// The example document in docs/floorplan-format.md (empty when the file cannot be read).
std::string docsExample();

}  // namespace libfloor::test
