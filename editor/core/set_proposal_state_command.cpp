// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/set_proposal_state_command.hpp"

namespace libfloor::editor {

SetProposalStateCommand::SetProposalStateCommand(std::shared_ptr<ProposalList> list, std::size_t index, ProposalState state,
                                                 const QString& text)
    : QUndoCommand(text), m_list(std::move(list)), m_index(index), m_before(m_list->proposals().at(index).state),
      m_after(state) {}

void SetProposalStateCommand::redo() { m_list->setState(m_index, m_after); }

void SetProposalStateCommand::undo() { m_list->setState(m_index, m_before); }

}  // namespace libfloor::editor
