// SPDX-License-Identifier: GPL-3.0-or-later
#include "gui/floors_panel.hpp"

#include "core/document.hpp"
#include "core/document_edits.hpp"
#include "core/element_properties.hpp"
#include "core/floor_commands.hpp"
#include "gui/property_table.hpp"

#include <libfloor/model/ids.hpp>

#include <QHBoxLayout>
#include <QListWidget>
#include <QPushButton>
#include <QVBoxLayout>

namespace libfloor::editor {

FloorsPanel::FloorsPanel(QWidget* parent) : QWidget(parent), m_list(new QListWidget(this)), m_table(new PropertyTable(this)) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->addWidget(m_list, 1);
    auto* buttons = new QHBoxLayout;
    auto button = [&](const QString& text, const QString& tip, auto slot) {
        auto* b = new QPushButton(text, this);
        b->setToolTip(tip);
        connect(b, &QPushButton::clicked, this, slot);
        buttons->addWidget(b);
        return b;
    };
    button(QStringLiteral("Add"), QStringLiteral("Add a floor above the highest one"), [this] { addFloor(); });
    button(QStringLiteral("Remove"), QStringLiteral("Remove the current floor with everything on it"), [this] {
        if (m_document && !m_current.empty()) emit status(removeFloor(*m_document, m_current));
    });
    button(QStringLiteral("Up"), QStringLiteral("Move earlier in the floor order"), [this] {
        if (!m_document) return;
        const auto index = floorIndex(m_document->building(), m_current);
        if (index && *index > 0) emit status(moveFloor(*m_document, m_current, *index - 1));
    });
    button(QStringLiteral("Down"), QStringLiteral("Move later in the floor order"), [this] {
        if (!m_document) return;
        const auto index = floorIndex(m_document->building(), m_current);
        if (index) emit status(moveFloor(*m_document, m_current, *index + 1));
    });
    layout->addLayout(buttons);
    layout->addWidget(m_table, 2);
    auto* backgroundButtons = new QHBoxLayout;
    auto* setBackground = new QPushButton(QStringLiteral("Background…"), this);
    auto* calibrate = new QPushButton(QStringLiteral("Calibrate…"), this);
    connect(setBackground, &QPushButton::clicked, this, &FloorsPanel::backgroundRequested);
    auto* georeference = new QPushButton(QStringLiteral("By georeference…"), this);
    georeference->setToolTip(QStringLiteral("Place a north-up background by the latitude and longitude of its corners"));
    connect(calibrate, &QPushButton::clicked, this, &FloorsPanel::calibrationRequested);
    connect(georeference, &QPushButton::clicked, this, &FloorsPanel::georeferencePlacementRequested);
    backgroundButtons->addWidget(setBackground);
    backgroundButtons->addWidget(calibrate);
    backgroundButtons->addWidget(georeference);
    layout->addLayout(backgroundButtons);

    connect(m_list, &QListWidget::currentRowChanged, this, [this](int row) {
        if (m_filling || !m_document || row < 0 || row >= static_cast<int>(m_document->building().floors.size())) return;
        m_current = m_document->building().floors[static_cast<std::size_t>(row)].id;
        refresh();
        emit currentFloorChanged(m_current);
    });
    connect(m_table, &PropertyTable::edited, this, [this](const std::string& key, const std::string& text) {
        if (!m_document) return;
        // "id" renames the floor; the window follows the rename (ChangeEvent::renamedFloor).
        const QString error = setFloorProperty(*m_document, m_current, key, text);
        if (!error.isEmpty()) refresh();  // show the value that is still in the model
        emit status(error);
    });
}

void FloorsPanel::setDocument(Document* document) {
    m_document = document;
    m_current = document && !document->building().floors.empty() ? document->building().floors.front().id : std::string{};
    refresh();
}

void FloorsPanel::setCurrentFloor(const std::string& floorId) {
    if (floorId == m_current) return;
    m_current = floorId;
    refresh();
    emit currentFloorChanged(m_current);
}

void FloorsPanel::refresh() {
    m_filling = true;
    m_list->clear();
    if (!m_document) {
        m_table->setRows({}, {});
        m_filling = false;
        return;
    }
    const Building& building = m_document->building();
    if (!findFloor(building, m_current)) m_current = building.floors.empty() ? std::string{} : building.floors.front().id;
    for (const Floor& floor : building.floors) {
        m_list->addItem(QStringLiteral("%1 — %2 (%3 m)")
                            .arg(QString::fromStdString(floor.id), QString::fromStdString(floor.name))
                            .arg(floor.elevation));
        if (floor.id == m_current) m_list->setCurrentRow(m_list->count() - 1);
    }
    std::vector<PropertyRow> rows;
    if (const Floor* floor = findFloor(building, m_current)) {
        const FloorProperties properties = propertiesOf(*floor);
        rows.push_back({PropertyInfo{"id", PropertyType::Text, {}}, floor->id});
        for (const PropertyInfo& info : floorProperties()) {
            if (!properties.background && info.key.rfind("background.", 0) == 0) continue;
            rows.push_back({info, floorProperty(properties, info.key)});
        }
    }
    m_table->setRows(rows, {});
    m_filling = false;
}

void FloorsPanel::addFloor() {
    if (!m_document) return;
    const Building& building = m_document->building();
    Floor floor;
    floor.id = makeUniqueId(building, "F");
    floor.name = "New floor";
    double top = 0.0;
    bool any = false;
    for (const Floor& f : building.floors) {
        if (!any || f.elevation + f.height > top) top = f.elevation + f.height;
        any = true;
    }
    floor.elevation = any ? top : 0.0;
    const std::string id = floor.id;
    const QString error = editor::addFloor(*m_document, std::move(floor));
    if (!error.isEmpty()) {
        emit status(error);
        return;
    }
    setCurrentFloor(id);
}

}  // namespace libfloor::editor
