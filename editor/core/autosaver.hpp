// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/recovery_store.hpp"

#include <QObject>
#include <QTimer>

namespace libfloor::editor {

class Document;

// Writes the document to the recovery store a while after each change, while it has unsaved
// changes; removes the recovery file once the document is saved (clean again).
class Autosaver : public QObject {
    Q_OBJECT
public:
    Autosaver(Document& document, RecoveryStore store, int delayMs = 30'000, QObject* parent = nullptr);
    ~Autosaver() override;

    // Writes now when there is something unsaved; returns false when the write failed.
    bool saveNow();
    const QString& lastError() const { return m_lastError; }

private:
    Document& m_document;
    RecoveryStore m_store;
    QTimer m_timer;
    QString m_lastError;
};

}  // namespace libfloor::editor
