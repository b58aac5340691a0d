// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <libfloor/model/building.hpp>

#include <map>
#include <set>
#include <string>
#include <string_view>

namespace libfloor::editor {

// Hands out fresh ids "<prefix>-<n>" for several new elements at once: unique in the building
// and among each other, n above every number already used with the prefix (as makeUniqueId).
class IdAllocator {
public:
    explicit IdAllocator(const Building& building);

    std::string next(std::string_view prefix);

    // The prefix a copy of `id` should get: the id without a trailing "-<n>", with a leading
    // "<fromFloor>-" replaced by "<toFloor>-" (copies onto another floor read naturally).
    static std::string prefixFor(const std::string& id, const std::string& fromFloor, const std::string& toFloor);

private:
    std::set<std::string> m_used;
    std::map<std::string, long long, std::less<>> m_largest;
};

}  // namespace libfloor::editor
