// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/document.hpp"
#include "core/element_value.hpp"

#include <vector>

namespace libfloor::editor {

// Adds elements at given places (drawing, dropping, pasting). Undo removes them again.
class AddElementsCommand : public DocumentCommand {
public:
    AddElementsCommand(Document& document, std::vector<PlacedElement> elements, const QString& text);

    void redo() override;
    void undo() override;

private:
    ChangeEvent event() const;

    std::vector<PlacedElement> m_elements;
};

}  // namespace libfloor::editor
