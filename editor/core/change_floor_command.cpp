// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/change_floor_command.hpp"

namespace libfloor::editor {

ChangeFloorCommand::ChangeFloorCommand(Document& document, std::string floorId, FloorProperties after,
                                       const QString& text, bool mergeable)
    : DocumentCommand(document, text), m_floorId(std::move(floorId)), m_after(std::move(after)),
      m_mergeable(mergeable) {
    if (const Floor* floor = findFloor(document.building(), m_floorId)) m_before = propertiesOf(*floor);
    else setObsolete(true);
}

void ChangeFloorCommand::redo() { apply(m_after); }
void ChangeFloorCommand::undo() { apply(m_before); }

bool ChangeFloorCommand::mergeWith(const QUndoCommand* other) {
    const auto* next = dynamic_cast<const ChangeFloorCommand*>(other);
    if (!next || !next->m_mergeable || next->m_floorId != m_floorId) return false;
    m_after = next->m_after;
    return true;
}

void ChangeFloorCommand::apply(const FloorProperties& properties) {
    Floor* floor = findFloor(building(), m_floorId);
    if (!floor) return;
    applyProperties(*floor, properties);
    notify({ChangeEvent::Type::Floors, {}, {m_floorId}});
}

}  // namespace libfloor::editor
