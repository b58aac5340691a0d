// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/building_properties.hpp"
#include "core/document.hpp"

namespace libfloor::editor {

// Changes the building's name, north angle, ground altitude or georeference.
class ChangeBuildingCommand : public DocumentCommand {
public:
    ChangeBuildingCommand(Document& document, BuildingProperties after, const QString& text);

    void redo() override;
    void undo() override;

private:
    void apply(const BuildingProperties& properties);

    BuildingProperties m_before;
    BuildingProperties m_after;
};

}  // namespace libfloor::editor
