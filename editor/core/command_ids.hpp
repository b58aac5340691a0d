// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

namespace libfloor::editor {

// QUndoCommand::id() values: commands with the same id may merge into one undo step (a drag
// pushes one command per mouse move; the stack keeps one).
enum CommandId {
    kChangeElementsCommandId = 1,
    kChangeFloorCommandId = 2,
};

}  // namespace libfloor::editor
