// SPDX-License-Identifier: GPL-3.0-or-later
#include "gui/property_panel.hpp"

#include "core/document.hpp"
#include "core/document_edits.hpp"
#include "core/element_properties.hpp"
#include "core/element_store.hpp"
#include "gui/property_table.hpp"

#include <QLabel>
#include <QVBoxLayout>

namespace libfloor::editor {

PropertyPanel::PropertyPanel(QWidget* parent)
    : QWidget(parent), m_title(new QLabel(this)), m_table(new PropertyTable(this)) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->addWidget(m_title);
    layout->addWidget(m_table);
    connect(m_table, &PropertyTable::edited, this, [this](const std::string& key, const std::string& text) {
        if (!m_document) return;
        // With nothing selected the panel shows the building itself.
        const QString error = m_ids.empty() ? editor::setBuildingProperty(*m_document, key, text)
                                            : editor::setProperty(*m_document, m_ids, key, text);
        if (!error.isEmpty()) {
            emit status(error);
            refresh();  // show the value that is still in the model
            return;
        }
        if (key == "id" && m_ids.size() == 1) m_ids = {text};
    });
    refresh();
}

void PropertyPanel::setDocument(Document* document) {
    m_document = document;
    m_ids.clear();
    refresh();
}

void PropertyPanel::setSelection(std::vector<std::string> ids) {
    m_ids = std::move(ids);
    refresh();
}

void PropertyPanel::refresh() {
    std::vector<PlacedElement> elements;
    if (m_document)
        for (const std::string& id : m_ids)
            if (auto placed = findElement(m_document->building(), id)) elements.push_back(std::move(*placed));
    if (m_document && m_ids.empty()) {
        m_title->setText(QStringLiteral("Building %1").arg(QString::fromStdString(m_document->building().id)));
        const BuildingProperties building = propertiesOf(m_document->building());
        std::vector<PropertyRow> rows;
        for (const PropertyInfo& info : buildingProperties()) rows.push_back({info, buildingProperty(building, info.key)});
        m_table->setRows(rows, {});
        return;
    }
    if (elements.empty()) {
        m_title->setText(QStringLiteral("Nothing selected"));
        m_table->setRows({}, {});
        return;
    }
    const ElementKind kind = kindOf(elements.front().value);
    for (const PlacedElement& element : elements)
        if (kindOf(element.value) != kind) {
            m_title->setText(QStringLiteral("%1 elements of different kinds").arg(elements.size()));
            m_table->setRows({}, {});
            return;
        }
    const QString kindName = QString::fromLatin1(toString(kind).data(), static_cast<qsizetype>(toString(kind).size()));
    m_title->setText(elements.size() == 1 ? QStringLiteral("%1 %2").arg(kindName, QString::fromStdString(idOf(elements.front().value)))
                                          : QStringLiteral("%1 × %2").arg(elements.size()).arg(kindName));
    std::vector<PropertyRow> rows;
    for (const PropertyInfo& info : elementProperties(kind)) {
        if (info.key == "id" && elements.size() > 1) continue;
        PropertyRow row{info, elementProperty(elements.front().value, info.key)};
        for (const PlacedElement& element : elements)
            if (elementProperty(element.value, info.key) != row.value) row.value.reset();
        rows.push_back(std::move(row));
    }
    std::vector<std::string> floorIds;
    for (const Floor& floor : m_document->building().floors) floorIds.push_back(floor.id);
    m_table->setRows(rows, floorIds);
}

}  // namespace libfloor::editor
