// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/add_elements_command.hpp"

#include "core/element_store.hpp"

namespace libfloor::editor {

AddElementsCommand::AddElementsCommand(Document& document, std::vector<PlacedElement> elements, const QString& text)
    : DocumentCommand(document, text), m_elements(std::move(elements)) {}

void AddElementsCommand::redo() {
    for (const PlacedElement& element : m_elements) insertElement(building(), element);
    notify(event());
}

void AddElementsCommand::undo() {
    // Reverse order: each removal then sees the container exactly as its insertion left it.
    for (auto it = m_elements.rbegin(); it != m_elements.rend(); ++it) takeElement(building(), idOf(it->value));
    notify(event());
}

ChangeEvent AddElementsCommand::event() const {
    ChangeEvent change;
    for (const PlacedElement& element : m_elements) {
        change.elementIds.push_back(idOf(element.value));
        change.floorIds.push_back(element.parentId);
    }
    return change;
}

}  // namespace libfloor::editor
