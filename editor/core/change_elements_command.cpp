// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/change_elements_command.hpp"

#include "core/element_store.hpp"

namespace libfloor::editor {

ChangeElementsCommand::ChangeElementsCommand(Document& document, std::vector<ElementChange> changes,
                                             const QString& text, bool mergeable)
    : DocumentCommand(document, text), m_changes(std::move(changes)), m_mergeable(mergeable) {
    for (const ElementChange& change : m_changes) {
        m_floors.push_back(floorOfElement(document.building(), change.before));
        const std::string after = floorOfElement(document.building(), change.after);
        if (after != m_floors.back()) m_floors.push_back(after);
    }
}

void ChangeElementsCommand::redo() {
    for (const ElementChange& change : m_changes) replaceElement(building(), idOf(change.before), change.after);
    notify(event());
}

void ChangeElementsCommand::undo() {
    for (auto it = m_changes.rbegin(); it != m_changes.rend(); ++it)
        replaceElement(building(), idOf(it->after), it->before);
    notify(event());
}

bool ChangeElementsCommand::mergeWith(const QUndoCommand* other) {
    const auto* next = dynamic_cast<const ChangeElementsCommand*>(other);
    if (!next || !next->m_mergeable || next->m_changes.size() != m_changes.size()) return false;
    for (std::size_t i = 0; i < m_changes.size(); ++i)
        if (idOf(m_changes[i].after) != idOf(next->m_changes[i].before)) return false;
    for (std::size_t i = 0; i < m_changes.size(); ++i) m_changes[i].after = next->m_changes[i].after;
    for (const std::string& floor : next->m_floors) m_floors.push_back(floor);
    return true;
}

ChangeEvent ChangeElementsCommand::event() const {
    ChangeEvent change;
    for (const ElementChange& c : m_changes) {
        change.elementIds.push_back(idOf(c.before));
        if (idOf(c.after) != idOf(c.before)) change.elementIds.push_back(idOf(c.after));
    }
    change.floorIds = m_floors;
    return change;
}

}  // namespace libfloor::editor
