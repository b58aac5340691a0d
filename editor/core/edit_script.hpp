// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// A small line-based language for editing a document through the same operations as the user
// interface (document_edits.hpp). Golden tests (tests/editor/cases/*/edit.txt) are written in
// it. One command per line, '#' starts a comment, words are separated by spaces, "quoted
// words" may hold spaces; ids are lists separated by commas:
//
//   add <kind> <floor|wall|-> key=value...      kind: wall, door, room, poi, access-point, ...
//   set <ids> key=value...                      each pair is one undo step
//   move <ids> <dx> <dy>
//   drag <ids> <dx> <dy> <steps>                `steps` mergeable moves: one undo step
//   rotate <ids> <degrees> [<cx> <cy>]
//   delete <ids>
//   copy <floor> <ids>
//   paste <floor> <dx> <dy>
//   add-floor key=value...                      id, name, elevation, height, slabThickness
//   remove-floor <floor>
//   move-floor <floor> <index>
//   floor <floor> key=value...                  id=<new id> renames the floor and its references
//   background <floor> <path> <x> <y> <width> <height>
//   calibrate <floor> <x1> <y1> <x2> <y2> <distance>
//   georeference-background <floor> <south-west lat> <lon> <north-east lat> <lon>
//   undo [<n>] | redo [<n>]

#include "core/document.hpp"

#include <QString>

#include <string>

namespace libfloor::editor {

class EditScript {
public:
    explicit EditScript(Document& document) : m_document(document) {}

    // Runs every line; stops at the first failing one. Returns "" or "line <n>: <message>".
    QString run(const QString& script);
    // One line; "" or the message.
    QString runLine(const QString& line);

private:
    Document& m_document;
    std::string m_clipboard;
};

}  // namespace libfloor::editor
