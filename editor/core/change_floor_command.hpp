// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/command_ids.hpp"
#include "core/document.hpp"
#include "core/floor_properties.hpp"

#include <string>

namespace libfloor::editor {

// Changes a floor's name, elevation, height, slab or background (calibration, opacity, lock,
// visibility). Mergeable changes of the same floor merge (an opacity slider is one step).
class ChangeFloorCommand : public DocumentCommand {
public:
    ChangeFloorCommand(Document& document, std::string floorId, FloorProperties after, const QString& text,
                       bool mergeable = false);

    void redo() override;
    void undo() override;
    int id() const override { return kChangeFloorCommandId; }
    bool mergeWith(const QUndoCommand* other) override;

private:
    void apply(const FloorProperties& properties);

    std::string m_floorId;
    FloorProperties m_before;
    FloorProperties m_after;
    bool m_mergeable;
};

}  // namespace libfloor::editor
