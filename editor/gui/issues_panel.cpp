// SPDX-License-Identifier: GPL-3.0-or-later
#include "gui/issues_panel.hpp"

#include <QHeaderView>

namespace libfloor::editor {
namespace {

void addRow(QTreeWidget* tree, const Diagnostic& d, const std::string& elementId, const QString& source) {
    QString message = QString::fromStdString(d.message);
    if (!d.hint.empty()) message += QStringLiteral(" — ") + QString::fromStdString(d.hint);
    auto* item = new QTreeWidgetItem(tree, {QString::fromLatin1(toString(d.severity)), QString::fromStdString(d.code),
                                            QString::fromStdString(elementId), source, message});
    item->setData(IssuesPanel::kElement, IssuesPanel::kElementRole, QString::fromStdString(elementId));
    item->setToolTip(IssuesPanel::kMessage, QString::fromStdString(d.pointer) + QStringLiteral("\n") + message);
    item->setToolTip(IssuesPanel::kSource, source);
    const QColor colour = d.severity == Severity::Error ? QColor(190, 0, 0) : d.severity == Severity::Warning ? QColor(170, 110, 0) : QColor(80, 80, 80);
    item->setForeground(IssuesPanel::kSeverity, colour);
}

}  // namespace

IssuesPanel::IssuesPanel(QWidget* parent) : QTreeWidget(parent) {
    setColumnCount(5);
    setHeaderLabels({QStringLiteral("Severity"), QStringLiteral("Code"), QStringLiteral("Element"), QStringLiteral("Source"),
                     QStringLiteral("Message")});
    setRootIsDecorated(false);
    header()->setStretchLastSection(true);
    connect(this, &QTreeWidget::itemClicked, this, [this](QTreeWidgetItem* item) {
        const QString id = item->data(kElement, kElementRole).toString();
        if (!id.isEmpty()) emit elementActivated(id.toStdString());
    });
}

void IssuesPanel::setDiagnostics(const std::vector<Diagnostic>& diagnostics) {
    m_diagnostics = diagnostics;
    rebuild();
}

void IssuesPanel::setImportIssues(std::vector<ImportIssue> issues) {
    m_importIssues = std::move(issues);
    rebuild();
}

void IssuesPanel::rebuild() {
    clear();
    for (const ImportIssue& issue : m_importIssues)
        addRow(this, issue.diagnostic, issue.elementId, QStringLiteral("import: ") + issue.source);
    // A validation diagnostic's element is the floorplan's own; its source, the JSON pointer.
    for (const Diagnostic& d : m_diagnostics) addRow(this, d, d.elementId, QString::fromStdString(d.pointer));
    for (int c = kSeverity; c < kMessage; ++c) resizeColumnToContents(c);
}

}  // namespace libfloor::editor
