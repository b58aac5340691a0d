// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/document.hpp"
#include "core/element_value.hpp"

#include <string>
#include <vector>

namespace libfloor::editor {

// Removes elements by id. Doors and windows whose wall is removed too go with their wall.
// Undo puts every element back at its old index.
class RemoveElementsCommand : public DocumentCommand {
public:
    RemoveElementsCommand(Document& document, std::vector<std::string> ids, const QString& text);

    void redo() override;
    void undo() override;

    // Ids that will actually be removed (after dropping children of removed walls and unknown ids).
    const std::vector<std::string>& ids() const { return m_ids; }

private:
    ChangeEvent event() const;

    std::vector<std::string> m_ids;
    std::vector<std::string> m_floors;
    std::vector<PlacedElement> m_removed;  // in removal order
};

}  // namespace libfloor::editor
