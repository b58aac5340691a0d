// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QWidget>

#include <string>
#include <vector>

class QLabel;

namespace libfloor::editor {

class Document;
class PropertyTable;

// The properties of the selected elements. With several elements of one kind selected, an
// edit applies to all of them in one undo step; values that differ show as "(mixed)".
class PropertyPanel : public QWidget {
    Q_OBJECT
public:
    explicit PropertyPanel(QWidget* parent = nullptr);

    void setDocument(Document* document);
    void setSelection(std::vector<std::string> ids);
    void refresh();

    PropertyTable* table() const { return m_table; }

signals:
    void status(const QString& message);

private:
    Document* m_document = nullptr;
    std::vector<std::string> m_ids;
    QLabel* m_title;
    PropertyTable* m_table;
};

}  // namespace libfloor::editor
