// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/autosaver.hpp"

#include "core/document.hpp"

namespace libfloor::editor {

Autosaver::Autosaver(Document& document, RecoveryStore store, int delayMs, QObject* parent)
    : QObject(parent), m_document(document), m_store(std::move(store)) {
    m_timer.setSingleShot(true);
    m_timer.setInterval(delayMs);
    connect(&m_timer, &QTimer::timeout, this, [this] { saveNow(); });
    connect(&document, &Document::changed, this, [this] { m_timer.start(); });
    connect(&document, &Document::dirtyChanged, this, [this](bool dirty) {
        if (!dirty) {
            m_timer.stop();
            m_store.discard(m_document.filePath());
        }
    });
}

Autosaver::~Autosaver() = default;

bool Autosaver::saveNow() {
    if (!m_document.isDirty()) return true;
    m_lastError.clear();
    return m_store.write(m_document.building(), m_document.filePath(), &m_lastError);
}

}  // namespace libfloor::editor
