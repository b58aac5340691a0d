// SPDX-License-Identifier: GPL-3.0-or-later
#include "gui/issues_panel.hpp"

#include <QHeaderView>

namespace libfloor::editor {

IssuesPanel::IssuesPanel(QWidget* parent) : QTreeWidget(parent) {
    setColumnCount(4);
    setHeaderLabels({QStringLiteral("Severity"), QStringLiteral("Code"), QStringLiteral("Element"), QStringLiteral("Message")});
    setRootIsDecorated(false);
    header()->setStretchLastSection(true);
    connect(this, &QTreeWidget::itemClicked, this, [this](QTreeWidgetItem* item) {
        const QString id = item->text(2);
        if (!id.isEmpty()) emit elementActivated(id.toStdString());
    });
}

void IssuesPanel::setDiagnostics(const std::vector<Diagnostic>& diagnostics) {
    clear();
    for (const Diagnostic& d : diagnostics) {
        QString message = QString::fromStdString(d.message);
        if (!d.hint.empty()) message += QStringLiteral(" — ") + QString::fromStdString(d.hint);
        auto* item = new QTreeWidgetItem(this, {QString::fromLatin1(toString(d.severity)), QString::fromStdString(d.code),
                                                QString::fromStdString(d.elementId), message});
        item->setToolTip(3, QString::fromStdString(d.pointer) + QStringLiteral("\n") + message);
        const QColor colour = d.severity == Severity::Error ? QColor(190, 0, 0) : d.severity == Severity::Warning ? QColor(170, 110, 0) : QColor(80, 80, 80);
        item->setForeground(0, colour);
    }
    for (int c = 0; c < 3; ++c) resizeColumnToContents(c);
}

}  // namespace libfloor::editor
