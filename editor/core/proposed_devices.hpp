// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The devices deployment planning proposed for the open document (Build ▸ Plan…,
// libfloor/plan/device_placement.hpp), each to be accepted (added to the document tagged
// "proposed", as `mapcompiler plan -o` writes it) or dropped, one by one. The list is not part of
// the document (nor of its file): accepting is one undo step on the document's stack (it adds
// the element and marks the proposal accepted; undo takes the element out and puts the
// proposal back to pending), dropping only marks the proposal dropped in the list and restoring
// puts it back to pending; neither is an undo step nor makes the document unsaved.

#include "core/document.hpp"
#include "core/element_value.hpp"

#include <libfloor/plan/device_placement.hpp>

#include <QObject>
#include <QString>

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace libfloor::editor {

enum class ProposalState { Pending, Accepted, Dropped };

struct Proposal {
    ProposedDevice device;
    std::string floorId;
    ElementValue element;  // the AccessPoint or Beacon an accept adds, tagged proposed
    ProposalState state = ProposalState::Pending;
};

class ProposalList : public QObject {
    Q_OBJECT
public:
    // The devices in the order the search chose them, with the elements withProposedDevices
    // makes of them in `building` (the building they were proposed for).
    ProposalList(const Building& building, const std::vector<ProposedDevice>& devices, const PlacementOptions& options);

    const std::vector<Proposal>& proposals() const { return m_proposals; }
    std::size_t size() const { return m_proposals.size(); }
    // The index of the proposal of a device id, or size() when there is none.
    std::size_t indexOf(const std::string& id) const;

    // For SetProposalStateCommand, dropProposal and restoreProposal.
    void setState(std::size_t index, ProposalState state);

signals:
    void changed();

private:
    std::vector<Proposal> m_proposals;
};

// Accepts a pending proposal: its element joins the document (one undo step with the state
// change). A non-empty return value says why it cannot be (not pending, its id taken since, its
// floor gone), and then nothing changed.
QString acceptProposal(Document& document, const std::shared_ptr<ProposalList>& list, std::size_t index);
// Drops a pending proposal (the list's state only: the document and its undo stack do not
// change); the same kind of message when it is not pending.
QString dropProposal(const std::shared_ptr<ProposalList>& list, std::size_t index);
// Puts a dropped proposal back to pending; a message when it is not dropped.
QString restoreProposal(const std::shared_ptr<ProposalList>& list, std::size_t index);

}  // namespace libfloor::editor
