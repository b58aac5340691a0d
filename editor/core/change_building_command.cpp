// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/change_building_command.hpp"

namespace libfloor::editor {

ChangeBuildingCommand::ChangeBuildingCommand(Document& document, BuildingProperties after, const QString& text)
    : DocumentCommand(document, text), m_before(propertiesOf(document.building())), m_after(std::move(after)) {}

void ChangeBuildingCommand::redo() { apply(m_after); }
void ChangeBuildingCommand::undo() { apply(m_before); }

void ChangeBuildingCommand::apply(const BuildingProperties& properties) {
    applyProperties(building(), properties);
    // No floor's drawing changes; listeners that show building-wide values re-read them.
    notify({ChangeEvent::Type::Floors, {}, {}});
}

}  // namespace libfloor::editor
