// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/recovery_store.hpp"

#include <QObject>
#include <QTimer>

namespace libfloor::editor {

class Document;

// When the autosaver writes, counted from the changes of a document with unsaved changes.
struct AutosaveTiming {
    int quietMs = 2'000;    // this long after the last change (a pause in the editing)
    int latestMs = 15'000;  // at the latest this long after the first change not yet written,
                            // however the editing goes on
};

// Writes the document to the recovery store after its changes (edits, undo, redo) while it has
// unsaved changes, as AutosaveTiming says; removes the recovery file once the document is
// clean again (saved, or undone back to the saved state).
class Autosaver : public QObject {
    Q_OBJECT
public:
    Autosaver(Document& document, RecoveryStore store, AutosaveTiming timing = {}, QObject* parent = nullptr);
    ~Autosaver() override;

    // Writes now when there is something unsaved; returns false when the write failed.
    bool saveNow();
    const QString& lastError() const { return m_lastError; }

signals:
    // A timed write failed; `error` names the file and the reason. The next change tries again.
    void saveFailed(const QString& error);

private:
    void onChange();
    void onTimer();

    Document& m_document;
    RecoveryStore m_store;
    QTimer m_quiet;
    QTimer m_latest;
    QString m_lastError;
};

}  // namespace libfloor::editor
