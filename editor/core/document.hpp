// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The open building: libfloor's model, the file it came from, the undo stack and the live
// validation result. Views read building() and listen to changed(); every change goes through
// a DocumentCommand pushed on undoStack(), so it can be undone.

#include "core/change_event.hpp"

#include <libfloor/diagnostics.hpp>
#include <libfloor/model/building.hpp>

#include <QObject>
#include <QString>
#include <QUndoStack>

#include <memory>
#include <vector>

namespace libfloor::editor {

class DocumentCommand;

// Only commands may obtain write access to the model.
class EditAccess {
    friend class DocumentCommand;
    EditAccess() = default;
};

class Document : public QObject {
    Q_OBJECT
public:
    explicit Document(Building building = {}, QString filePath = {}, QObject* parent = nullptr);
    ~Document() override;

    // Loads a floorplan; nullptr when it cannot be read (the diagnostics say why). Warnings of a
    // readable file are returned too.
    static std::unique_ptr<Document> open(const QString& path, std::vector<Diagnostic>* diagnostics);

    const Building& building() const { return m_building; }
    Building& mutableBuilding(EditAccess) { return m_building; }

    QUndoStack* undoStack() { return &m_undoStack; }
    const QUndoStack* undoStack() const { return &m_undoStack; }

    const QString& filePath() const { return m_filePath; }
    void setFilePath(const QString& path);

    // Unsaved changes: the undo stack is away from its clean state, or the content did not come
    // from the file (recovered or imported).
    bool isDirty() const;
    void markUnsaved();

    // Atomic save (a temporary file renamed over the target). On success the document becomes
    // clean and takes `path` as its file path. On failure the old file is untouched.
    bool save(const QString& path, QString* error);

    // Validation of the current model and, when it has no errors, the input limits' errors
    // (docs/limits.md): computed on first use after each change.
    const std::vector<Diagnostic>& diagnostics() const;

    // Called by commands after they changed the model.
    void notifyChanged(const ChangeEvent& event);

signals:
    void changed(const libfloor::editor::ChangeEvent& event);
    void dirtyChanged(bool dirty);
    void filePathChanged(const QString& path);

private:
    void updateDirty();

    Building m_building;
    QString m_filePath;
    QUndoStack m_undoStack;
    bool m_unsavedOutsideStack = false;
    bool m_lastDirty = false;
    mutable bool m_diagnosticsValid = false;
    mutable std::vector<Diagnostic> m_diagnostics;
};

// Base of every editing command: gives write access to the document's model.
class DocumentCommand : public QUndoCommand {
public:
    explicit DocumentCommand(Document& document, const QString& text, QUndoCommand* parent = nullptr)
        : QUndoCommand(text, parent), m_document(document) {}

protected:
    Document& document() const { return m_document; }
    Building& building() const { return m_document.mutableBuilding(EditAccess{}); }
    void notify(const ChangeEvent& event) const { m_document.notifyChanged(event); }

private:
    Document& m_document;
};

}  // namespace libfloor::editor
