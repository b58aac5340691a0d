// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/proposed_devices.hpp"

#include <QUndoCommand>

#include <cstddef>
#include <memory>

namespace libfloor::editor {

// Moves one proposal of a ProposalList from one state to another; undo moves it back. The list
// is shared so that the command outlives a newer plan replacing it in the window.
class SetProposalStateCommand : public QUndoCommand {
public:
    SetProposalStateCommand(std::shared_ptr<ProposalList> list, std::size_t index, ProposalState state, const QString& text);

    void redo() override;
    void undo() override;

private:
    std::shared_ptr<ProposalList> m_list;
    std::size_t m_index;
    ProposalState m_before;
    ProposalState m_after;
};

}  // namespace libfloor::editor
