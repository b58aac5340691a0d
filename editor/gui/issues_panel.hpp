// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/import_issues.hpp"

#include <libfloor/diagnostics.hpp>

#include <QTreeWidget>

#include <string>
#include <vector>

namespace libfloor::editor {

// The importer's notes on the building it made (listed first, until another building is set)
// and the live validation: every diagnostic with its severity, code, element, source and
// message. Clicking one asks the window to show and select its element (kElementRole of the
// Element column), for an importer's note the element built from its source feature.
class IssuesPanel : public QTreeWidget {
    Q_OBJECT
public:
    enum Column { kSeverity, kCode, kElement, kSource, kMessage };
    static constexpr int kElementRole = Qt::UserRole;

    explicit IssuesPanel(QWidget* parent = nullptr);

    void setDiagnostics(const std::vector<Diagnostic>& diagnostics);
    void setImportIssues(std::vector<ImportIssue> issues);
    const std::vector<ImportIssue>& importIssues() const { return m_importIssues; }

signals:
    void elementActivated(const std::string& elementId);

private:
    void rebuild();

    std::vector<Diagnostic> m_diagnostics;
    std::vector<ImportIssue> m_importIssues;
};

}  // namespace libfloor::editor
