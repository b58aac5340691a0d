// SPDX-License-Identifier: GPL-3.0-or-later
#include "checks.hpp"

#include <libfloor/model/ids.hpp>

#include <map>

namespace libfloor::validation {

void checkIds(ValidationContext& context) {
    std::map<std::string, std::string, std::less<>> firstPointer;
    forEachElementId(context.building(), [&](const std::string& id, const std::string& pointer) {
        if (id.empty()) {
            context.sink().report("empty-id", id, pointer, "The element at " + pointer + " has no id.",
                                  "Give it an id that no other element of the building uses.");
            return;
        }
        const auto [it, inserted] = firstPointer.emplace(id, pointer);
        if (inserted) return;
        context.sink().report("duplicate-id", id, pointer,
                              "The id '" + id + "' at " + pointer + " is already used by the element at " +
                                  it->second + ".",
                              "Rename one of the two elements; ids must be unique in the whole building.");
    });
}

}  // namespace libfloor::validation
