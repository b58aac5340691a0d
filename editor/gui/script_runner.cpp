// SPDX-License-Identifier: GPL-3.0-or-later
#include "gui/script_runner.hpp"

#include "core/document.hpp"
#include "gui/main_window.hpp"

#include <QApplication>
#include <QFile>
#include <QProcess>
#include <QTimer>

#include <cstdio>

namespace libfloor::editor {

ScriptRunner::ScriptRunner(MainWindow& window, QString file, QStringList lines, QObject* parent)
    : QObject(parent), m_window(window), m_file(std::move(file)), m_lines(std::move(lines)) {}

std::unique_ptr<ScriptRunner> ScriptRunner::fromFile(MainWindow& window, const QString& file, QString* error) {
    QFile in(file);
    if (!in.open(QIODevice::ReadOnly | QIODevice::Text)) {
        if (error) *error = QStringLiteral("%1: cannot read the script: %2").arg(file, in.errorString());
        return nullptr;
    }
    return std::make_unique<ScriptRunner>(window, file, QString::fromUtf8(in.readAll()).split('\n'));
}

void ScriptRunner::start() { QTimer::singleShot(0, this, &ScriptRunner::runNext); }

void ScriptRunner::runNext() {
    if (m_next < m_lines.size()) {
        const int number = ++m_next;
        int delayMs = 0;
        if (const QString error = runLine(m_lines[number - 1], delayMs); !error.isEmpty()) {
            fail(QStringLiteral("line %1: %2").arg(number).arg(error));
            return;
        }
        std::printf("script line %d: done\n", number);
        std::fflush(stdout);
        // One line per turn of the event loop: views, timers and the autosave run in between.
        QTimer::singleShot(delayMs, this, &ScriptRunner::runNext);
    }
}

QString ScriptRunner::runLine(const QString& line, int& delayMs) {
    const QStringList words = QProcess::splitCommand(line.trimmed());
    const QString verb = words.isEmpty() ? QString() : words.front();
    if (verb == "wait") {
        bool ok = false;
        delayMs = words.size() == 2 ? words[1].toInt(&ok) : -1;
        if (!ok || delayMs < 0) return QStringLiteral("usage: wait <ms>, ms a whole number >= 0");
        return {};
    }
    if (verb == "save") {
        if (words.size() > 2) return QStringLiteral("usage: save [<path>]");
        const QString path = words.size() == 2 ? words[1] : m_window.document()->filePath();
        if (path.isEmpty()) return QStringLiteral("save: the document has no file yet; give a path");
        QString error;
        return m_window.saveTo(path, &error) ? QString() : error;
    }
    if (verb == "quit") {
        if (words.size() != 1) return QStringLiteral("usage: quit");
        if (m_window.document()->isDirty()) return QStringLiteral("quit: the document has unsaved changes; save first");
        m_window.close();
        return {};
    }
    // The window may hold another document than at the last line (a recovery, an import):
    // the edit script follows it, its clipboard starts empty then.
    if (m_window.document() != m_scriptDocument) {
        m_scriptDocument = m_window.document();
        m_script = std::make_unique<EditScript>(*m_scriptDocument);
    }
    return m_script->runLine(line);
}

void ScriptRunner::fail(const QString& message) {
    std::fprintf(stderr, "floor-editor: %s: %s\n", qPrintable(m_file), qPrintable(message));
    QApplication::exit(1);
}

}  // namespace libfloor::editor
