// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <libfloor/diagnostics.hpp>

#include <QTreeWidget>

#include <string>
#include <vector>

namespace libfloor::editor {

// Live validation: every diagnostic with its severity, code, element and message; activating
// one asks the window to show and select that element.
class IssuesPanel : public QTreeWidget {
    Q_OBJECT
public:
    explicit IssuesPanel(QWidget* parent = nullptr);

    void setDiagnostics(const std::vector<Diagnostic>& diagnostics);

signals:
    void elementActivated(const std::string& elementId);
};

}  // namespace libfloor::editor
