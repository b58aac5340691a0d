// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Crash recovery: unsaved work is written now and then to a recovery file in a directory of
// its own (never over the document). On the next start the editor offers what it finds there.

#include <libfloor/model/building.hpp>

#include <QString>

#include <vector>

namespace libfloor::editor {

struct RecoveryEntry {
    QString recoveryFile;   // the saved building
    QString documentPath;   // the file it belongs to; empty for a document never saved
};

class RecoveryStore {
public:
    explicit RecoveryStore(QString directory);

    // The editor's default: a "recovery" folder in the user's application data.
    static QString defaultDirectory();

    // Writes atomically; false and `error` set when the directory or file cannot be written.
    bool write(const Building& building, const QString& documentPath, QString* error = nullptr) const;
    // After a save or a deliberate close: the recovery file is no longer needed.
    void discard(const QString& documentPath) const;
    // Recovery files left by earlier sessions, sorted by file name.
    std::vector<RecoveryEntry> entries() const;

    QString recoveryFileFor(const QString& documentPath) const;

private:
    QString m_directory;
};

}  // namespace libfloor::editor
