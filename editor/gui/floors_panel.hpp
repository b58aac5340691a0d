// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QWidget>

#include <string>

class QListWidget;

namespace libfloor::editor {

class Document;
class PropertyTable;

// The floors of the building: pick the one to edit, add, remove and reorder floors, edit the
// current floor's elevation, height and background (through commands).
class FloorsPanel : public QWidget {
    Q_OBJECT
public:
    explicit FloorsPanel(QWidget* parent = nullptr);

    void setDocument(Document* document);
    void refresh();
    void setCurrentFloor(const std::string& floorId);
    std::string currentFloor() const { return m_current; }

signals:
    void currentFloorChanged(const std::string& floorId);
    void backgroundRequested();
    void calibrationRequested();
    void georeferencePlacementRequested();
    void status(const QString& message);

private:
    void addFloor();

    Document* m_document = nullptr;
    std::string m_current;
    QListWidget* m_list;
    PropertyTable* m_table;
    bool m_filling = false;
};

}  // namespace libfloor::editor
