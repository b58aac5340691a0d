// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <string>
#include <vector>

namespace libfloor::editor {

// What a command changed, so that views redraw only what they must.
struct ChangeEvent {
    enum class Type {
        Elements,  // elements were added, changed or removed (ids and floors below)
        Floors,    // floors were added, removed, reordered or their properties changed
        Building,  // the whole building was replaced (load, recovery)
    };
    Type type = Type::Elements;
    std::vector<std::string> elementIds;  // added, changed or removed elements
    std::vector<std::string> floorIds;    // floors whose drawing is affected
    std::string renamedFloor;             // Floors: a floor was renamed from floorIds.front() to this id
};

}  // namespace libfloor::editor
