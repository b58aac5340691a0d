// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/document.hpp"

#include <libfloor/io/floorplan_json.hpp>
#include <libfloor/validate/input_limits.hpp>
#include <libfloor/validate/validate.hpp>

namespace libfloor::editor {

Document::Document(Building building, QString filePath, QObject* parent)
    : QObject(parent), m_building(std::move(building)), m_filePath(std::move(filePath)) {
    connect(&m_undoStack, &QUndoStack::cleanChanged, this, [this] { updateDirty(); });
    connect(&m_undoStack, &QUndoStack::indexChanged, this, [this] { updateDirty(); });
}

Document::~Document() {
    // Commands refer to the document: drop them before the model goes.
    m_undoStack.clear();
}

std::unique_ptr<Document> Document::open(const QString& path, std::vector<Diagnostic>* diagnostics) {
    LoadResult result = loadFloorplan(path.toStdString());
    if (diagnostics) *diagnostics = result.diagnostics;
    if (!result.building || hasErrors(result.diagnostics)) return nullptr;
    return std::make_unique<Document>(std::move(*result.building), path);
}

void Document::setFilePath(const QString& path) {
    if (path == m_filePath) return;
    m_filePath = path;
    emit filePathChanged(path);
}

bool Document::isDirty() const { return m_unsavedOutsideStack || !m_undoStack.isClean(); }

void Document::markUnsaved() {
    m_unsavedOutsideStack = true;
    updateDirty();
}

bool Document::save(const QString& path, QString* error) {
    std::string message;
    if (!saveFloorplan(m_building, path.toStdString(), &message)) {
        if (error) *error = QString::fromStdString(message);
        return false;
    }
    m_unsavedOutsideStack = false;
    m_undoStack.setClean();
    setFilePath(path);
    updateDirty();
    return true;
}

const std::vector<Diagnostic>& Document::diagnostics() const {
    if (!m_diagnosticsValid) {
        m_diagnostics = validateBuilding(m_building);
        // What a build refuses up front (docs/limits.md), counted as `mapcompiler validate` and
        // the build's validate stage count it: on a building without validation errors.
        if (!hasErrors(m_diagnostics)) {
            const std::vector<Diagnostic> limits = checkInputLimits(m_building);
            m_diagnostics.insert(m_diagnostics.end(), limits.begin(), limits.end());
        }
        m_diagnosticsValid = true;
    }
    return m_diagnostics;
}

void Document::notifyChanged(const ChangeEvent& event) {
    m_diagnosticsValid = false;
    emit changed(event);
}

void Document::updateDirty() {
    const bool dirty = isDirty();
    if (dirty == m_lastDirty) return;
    m_lastDirty = dirty;
    emit dirtyChanged(dirty);
}

}  // namespace libfloor::editor
