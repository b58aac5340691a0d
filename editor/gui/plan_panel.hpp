// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The Plan dock: the devices Build ▸ Plan… proposed, one row each (id, floor, position, its
// floor's p90 before → after it, pending / accepted / dropped), with Accept and Drop for
// the selected pending one and Restore for a dropped one. The window does the edits
// (acceptProposal, dropProposal, restoreProposal).

#include <QWidget>

#include <cstddef>
#include <memory>

class QLabel;
class QPushButton;
class QTableWidget;

namespace libfloor::editor {

class ProposalList;

class PlanPanel : public QWidget {
    Q_OBJECT
public:
    explicit PlanPanel(QWidget* parent = nullptr);

    // Null clears the panel.
    void setProposals(std::shared_ptr<ProposalList> list, const QString& summary);
    void refresh();
    QTableWidget* table() const { return m_table; }
    // The selected row, or -1.
    int selectedRow() const;

signals:
    void acceptRequested(std::size_t index);
    void dropRequested(std::size_t index);
    void restoreRequested(std::size_t index);
    void proposalActivated(std::size_t index);

private:
    void updateButtons();

    std::shared_ptr<ProposalList> m_list;
    QLabel* m_summary;
    QTableWidget* m_table;
    QPushButton* m_accept;
    QPushButton* m_drop;
    QPushButton* m_restore;
};

}  // namespace libfloor::editor
