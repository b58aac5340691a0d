// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <libfloor/model/building.hpp>

#include <functional>
#include <string>
#include <string_view>

namespace libfloor {

// Calls `visit(id, jsonPointer)` for every element id in the building, in file order. The
// pointer is where the element sits in the source file (RFC 6901), e.g. "/floors/0/walls/3".
void forEachElementId(const Building& building,
                      const std::function<void(const std::string& id, const std::string& pointer)>& visit);

// A fresh id "<prefix>-<n>" not used anywhere in the building; n is one more than the largest
// number already used with that prefix, so ids never get reused after a delete-then-add.
std::string makeUniqueId(const Building& building, std::string_view prefix);

// Finds where an element with this id sits in the source file; empty when there is none.
std::string jsonPointerOf(const Building& building, const std::string& id);

}  // namespace libfloor
