// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/remove_elements_command.hpp"

#include "core/element_store.hpp"

#include <algorithm>

namespace libfloor::editor {

RemoveElementsCommand::RemoveElementsCommand(Document& document, std::vector<std::string> ids, const QString& text)
    : DocumentCommand(document, text) {
    const Building& model = document.building();
    for (const std::string& id : ids) {
        const auto placed = findElement(model, id);
        if (!placed || std::find(m_ids.begin(), m_ids.end(), id) != m_ids.end()) continue;
        const ElementKind kind = kindOf(placed->value);
        const bool onRemovedWall = (kind == ElementKind::Door || kind == ElementKind::Window) &&
                                   std::find(ids.begin(), ids.end(), placed->parentId) != ids.end();
        if (onRemovedWall) continue;
        m_ids.push_back(id);
        m_floors.push_back(floorOfElement(model, placed->value));
    }
}

void RemoveElementsCommand::redo() {
    m_removed.clear();
    for (const std::string& id : m_ids)
        if (auto taken = takeElement(building(), id)) m_removed.push_back(std::move(*taken));
    notify(event());
}

void RemoveElementsCommand::undo() {
    // Reverse order of removal restores every index exactly.
    for (auto it = m_removed.rbegin(); it != m_removed.rend(); ++it) insertElement(building(), *it);
    m_removed.clear();
    notify(event());
}

ChangeEvent RemoveElementsCommand::event() const {
    ChangeEvent change;
    change.elementIds = m_ids;
    change.floorIds = m_floors;
    return change;
}

}  // namespace libfloor::editor
