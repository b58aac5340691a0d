// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/autosaver.hpp"

#include "core/document.hpp"

namespace libfloor::editor {

Autosaver::Autosaver(Document& document, RecoveryStore store, AutosaveTiming timing, QObject* parent)
    : QObject(parent), m_document(document), m_store(std::move(store)) {
    m_quiet.setSingleShot(true);
    m_quiet.setInterval(timing.quietMs);
    m_latest.setSingleShot(true);
    m_quiet.setTimerType(Qt::PreciseTimer);  // a coarse timer may fire 5 % early
    m_latest.setTimerType(Qt::PreciseTimer);
    m_latest.setInterval(timing.latestMs);
    connect(&m_quiet, &QTimer::timeout, this, &Autosaver::onTimer);
    connect(&m_latest, &QTimer::timeout, this, &Autosaver::onTimer);
    connect(&document, &Document::changed, this, &Autosaver::onChange);
    connect(document.undoStack(), &QUndoStack::indexChanged, this, &Autosaver::onChange);
    connect(&document, &Document::dirtyChanged, this, [this](bool dirty) {
        if (dirty) return;
        m_quiet.stop();
        m_latest.stop();
        m_store.discard(m_document.filePath());
    });
}

Autosaver::~Autosaver() = default;

void Autosaver::onChange() {
    m_quiet.start();  // restarts: the quiet period counts from the last change
    if (!m_latest.isActive()) m_latest.start();  // never restarted: bounds the delay of the first
}

void Autosaver::onTimer() {
    m_quiet.stop();
    m_latest.stop();
    if (!saveNow()) emit saveFailed(m_lastError);
}

bool Autosaver::saveNow() {
    if (!m_document.isDirty()) return true;
    m_lastError.clear();
    return m_store.write(m_document.building(), m_document.filePath(), &m_lastError);
}

}  // namespace libfloor::editor
