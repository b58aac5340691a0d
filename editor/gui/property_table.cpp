// SPDX-License-Identifier: GPL-3.0-or-later
#include "gui/property_table.hpp"

#include <QComboBox>
#include <QHeaderView>
#include <QLineEdit>

namespace libfloor::editor {

PropertyTable::PropertyTable(QWidget* parent) : QTableWidget(parent) {
    setColumnCount(2);
    setHorizontalHeaderLabels({QStringLiteral("Property"), QStringLiteral("Value")});
    horizontalHeader()->setStretchLastSection(true);
    verticalHeader()->hide();
    setSelectionMode(QAbstractItemView::NoSelection);
    setEditTriggers(QAbstractItemView::NoEditTriggers);
}

void PropertyTable::setRows(const std::vector<PropertyRow>& rows, const std::vector<std::string>& floorIds) {
    m_filling = true;
    clearContents();
    setRowCount(static_cast<int>(rows.size()));
    for (int r = 0; r < static_cast<int>(rows.size()); ++r) {
        const PropertyRow& row = rows[static_cast<std::size_t>(r)];
        const QString key = QString::fromStdString(row.info.key);
        auto* label = new QTableWidgetItem(key);
        label->setFlags(Qt::ItemIsEnabled);
        setItem(r, 0, label);
        const QString value = row.value ? QString::fromStdString(*row.value) : QString();
        std::vector<std::string> choices = row.info.choices;
        if (row.info.type == PropertyType::Bool) choices = {"true", "false"};
        if (row.info.type == PropertyType::FloorRef) choices = floorIds;
        if (!choices.empty()) {
            auto* combo = new QComboBox;
            combo->setObjectName(key);
            if (!row.value) combo->addItem(QStringLiteral("(mixed)"));
            for (const std::string& choice : choices) combo->addItem(QString::fromStdString(choice));
            if (row.info.type == PropertyType::FloorRef) combo->setEditable(true);
            combo->setCurrentText(row.value ? value : QStringLiteral("(mixed)"));
            connect(combo, &QComboBox::textActivated, this, [this, key = row.info.key](const QString& text) {
                if (!m_filling && text != QLatin1String("(mixed)")) emit edited(key, text.toStdString());
            });
            setCellWidget(r, 1, combo);
        } else {
            auto* edit = new QLineEdit(value);
            edit->setObjectName(key);
            edit->setFrame(false);
            // A value wider than the column shows its beginning, not its end.
            edit->setCursorPosition(0);
            if (!row.value) edit->setPlaceholderText(QStringLiteral("(mixed)"));
            if (row.info.readOnly) {  // information only: never reported as an edit
                edit->setReadOnly(true);
                edit->setToolTip(QStringLiteral("read-only"));
                setCellWidget(r, 1, edit);
                continue;
            }
            connect(edit, &QLineEdit::editingFinished, this, [this, edit, key = row.info.key, original = value] {
                if (!m_filling && edit->isModified() && edit->text() != original) {
                    edit->setModified(false);
                    emit edited(key, edit->text().toStdString());
                }
            });
            setCellWidget(r, 1, edit);
        }
    }
    resizeColumnToContents(0);
    m_filling = false;
}

}  // namespace libfloor::editor
