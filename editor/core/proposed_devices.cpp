// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/proposed_devices.hpp"

#include "core/document_edits.hpp"
#include "core/element_store.hpp"
#include "core/set_proposal_state_command.hpp"

#include <QUndoStack>

namespace libfloor::editor {

ProposalList::ProposalList(const Building& building, const std::vector<ProposedDevice>& devices,
                           const PlacementOptions& options) {
    const Building withDevices = withProposedDevices(building, devices, options);
    for (const ProposedDevice& d : devices) {
        Proposal p;
        p.device = d;
        p.floorId = building.floors.at(d.floor).id;
        if (d.beacon) {
            for (const Beacon& b : withDevices.beacons)
                if (b.id == d.id) p.element = b;
        } else {
            for (const AccessPoint& ap : withDevices.accessPoints)
                if (ap.id == d.id) p.element = ap;
        }
        m_proposals.push_back(std::move(p));
    }
}

std::size_t ProposalList::indexOf(const std::string& id) const {
    for (std::size_t i = 0; i < m_proposals.size(); ++i)
        if (m_proposals[i].device.id == id) return i;
    return m_proposals.size();
}

void ProposalList::setState(std::size_t index, ProposalState state) {
    m_proposals.at(index).state = state;
    emit changed();
}

namespace {

QString notPending(const Proposal& p) {
    const QString id = QString::fromStdString(p.device.id);
    return p.state == ProposalState::Accepted ? QStringLiteral("The proposed device '%1' is already accepted.").arg(id)
                                              : QStringLiteral("The proposed device '%1' was dropped.").arg(id);
}

}  // namespace

QString acceptProposal(Document& document, const std::shared_ptr<ProposalList>& list, std::size_t index) {
    if (!list || index >= list->size()) return QStringLiteral("There is no such proposed device.");
    const Proposal& p = list->proposals()[index];
    if (p.state != ProposalState::Pending) return notPending(p);
    const QString id = QString::fromStdString(p.device.id);
    if (!findFloor(document.building(), p.floorId))
        return QStringLiteral("The floor '%1' of the proposed device '%2' is no longer in the building.")
            .arg(QString::fromStdString(p.floorId), id);
    if (findElement(document.building(), p.device.id) || findFloor(document.building(), p.device.id))
        return QStringLiteral("The id '%1' of the proposed device is used by now; plan again.").arg(id);
    QUndoStack* stack = document.undoStack();
    stack->beginMacro(QStringLiteral("Accept proposed %1").arg(id));
    const QString error = addElement(document, p.element, p.floorId);
    if (error.isEmpty())
        stack->push(new SetProposalStateCommand(list, index, ProposalState::Accepted, QStringLiteral("Accept %1").arg(id)));
    stack->endMacro();
    return error;
}

QString dropProposal(const std::shared_ptr<ProposalList>& list, std::size_t index) {
    if (!list || index >= list->size()) return QStringLiteral("There is no such proposed device.");
    const Proposal& p = list->proposals()[index];
    if (p.state != ProposalState::Pending) return notPending(p);
    list->setState(index, ProposalState::Dropped);
    return {};
}

QString restoreProposal(const std::shared_ptr<ProposalList>& list, std::size_t index) {
    if (!list || index >= list->size()) return QStringLiteral("There is no such proposed device.");
    const Proposal& p = list->proposals()[index];
    if (p.state != ProposalState::Dropped)
        return QStringLiteral("The proposed device '%1' was not dropped.").arg(QString::fromStdString(p.device.id));
    list->setState(index, ProposalState::Pending);
    return {};
}

}  // namespace libfloor::editor
