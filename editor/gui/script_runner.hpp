// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// floor-editor --script FILE: runs an edit script (core/edit_script.hpp) in the running editor,
// on whatever document the window holds, one line per turn of the event loop, so the window,
// the autosave and the rest of the editor work between the lines as they do between a user's
// edits. Besides the edit script's commands it knows three of its own:
//
//   wait <ms>        pause before the next line
//   save [<path>]    save the document (to <path>: it becomes the document's file)
//   quit             close the editor; refused while there are unsaved changes
//
// Each line done is reported on stdout ("script line <n>: done"); the first failing line is
// reported on stderr ("floor-editor: <file>: line <n>: <message>") and ends the editor with 1.

#include "core/edit_script.hpp"

#include <QObject>
#include <QString>
#include <QStringList>

#include <memory>

namespace libfloor::editor {

class Document;
class MainWindow;

class ScriptRunner : public QObject {
    Q_OBJECT
public:
    ScriptRunner(MainWindow& window, QString file, QStringList lines, QObject* parent = nullptr);

    // Reads `file`; null and `error` set when it cannot be read.
    static std::unique_ptr<ScriptRunner> fromFile(MainWindow& window, const QString& file, QString* error);

    // Runs the first line at the next turn of the event loop.
    void start();

private:
    void runNext();
    // "" or the line's error; sets `delayMs` for a wait.
    QString runLine(const QString& line, int& delayMs);
    void fail(const QString& message);

    MainWindow& m_window;
    QString m_file;
    QStringList m_lines;
    int m_next = 0;
    Document* m_scriptDocument = nullptr;
    std::unique_ptr<EditScript> m_script;
};

}  // namespace libfloor::editor
