// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/command_ids.hpp"
#include "core/document.hpp"
#include "core/element_value.hpp"

#include <string>
#include <vector>

namespace libfloor::editor {

struct ElementChange {
    ElementValue before;
    ElementValue after;  // may carry a new id
};

// Replaces elements by new values: property edits, moves, rotations, vertex drags. A mergeable
// command merges into the previous change of the same elements, so a drag is one undo step.
class ChangeElementsCommand : public DocumentCommand {
public:
    ChangeElementsCommand(Document& document, std::vector<ElementChange> changes, const QString& text,
                          bool mergeable = false);

    void redo() override;
    void undo() override;
    int id() const override { return kChangeElementsCommandId; }
    bool mergeWith(const QUndoCommand* other) override;

private:
    ChangeEvent event() const;

    std::vector<ElementChange> m_changes;
    std::vector<std::string> m_floors;
    bool m_mergeable;
};

}  // namespace libfloor::editor
