// SPDX-License-Identifier: GPL-3.0-or-later
#include "gui/plan_panel.hpp"

#include "core/proposed_devices.hpp"

#include <libfloor/io/number_format.hpp>

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

namespace libfloor::editor {

namespace {

QString metres(double value) { return QString::fromStdString(libfloor::formatNumber(value, 2)); }

QString stateName(ProposalState state) {
    switch (state) {
    case ProposalState::Pending: return QStringLiteral("pending");
    case ProposalState::Accepted: return QStringLiteral("accepted");
    case ProposalState::Dropped: return QStringLiteral("dropped");
    }
    return {};
}

}  // namespace

PlanPanel::PlanPanel(QWidget* parent)
    : QWidget(parent), m_summary(new QLabel), m_table(new QTableWidget(0, 5)), m_accept(new QPushButton(QStringLiteral("Accept"))),
      m_drop(new QPushButton(QStringLiteral("Drop"))), m_restore(new QPushButton(QStringLiteral("Restore"))) {
    m_table->setObjectName(QStringLiteral("planProposals"));
    m_accept->setObjectName(QStringLiteral("planAccept"));
    m_drop->setObjectName(QStringLiteral("planDrop"));
    m_restore->setObjectName(QStringLiteral("planRestore"));
    m_drop->setToolTip(QStringLiteral("Take the proposal off the plan (the document does not change; Restore brings it back)"));
    m_summary->setWordWrap(true);
    m_summary->setText(QStringLiteral("Build ▸ Plan… proposes beacons and access points here."));
    m_table->setHorizontalHeaderLabels({QStringLiteral("Device"), QStringLiteral("Floor"), QStringLiteral("Position (m)"),
                                        QStringLiteral("Floor p90 (m)"), QStringLiteral("State")});
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_table->setSelectionMode(QAbstractItemView::SingleSelection);
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->verticalHeader()->hide();
    m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(m_accept);
    buttons->addWidget(m_drop);
    buttons->addWidget(m_restore);
    buttons->addStretch();
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(m_summary);
    layout->addWidget(m_table);
    layout->addLayout(buttons);
    connect(m_table, &QTableWidget::itemSelectionChanged, this, [this] {
        updateButtons();
        if (selectedRow() >= 0) emit proposalActivated(static_cast<std::size_t>(selectedRow()));
    });
    connect(m_accept, &QPushButton::clicked, this, [this] {
        if (selectedRow() >= 0) emit acceptRequested(static_cast<std::size_t>(selectedRow()));
    });
    connect(m_drop, &QPushButton::clicked, this, [this] {
        if (selectedRow() >= 0) emit dropRequested(static_cast<std::size_t>(selectedRow()));
    });
    connect(m_restore, &QPushButton::clicked, this, [this] {
        if (selectedRow() >= 0) emit restoreRequested(static_cast<std::size_t>(selectedRow()));
    });
    updateButtons();
}

void PlanPanel::setProposals(std::shared_ptr<ProposalList> list, const QString& summary) {
    if (m_list) disconnect(m_list.get(), nullptr, this, nullptr);
    m_list = std::move(list);
    m_summary->setText(summary);
    if (m_list) connect(m_list.get(), &ProposalList::changed, this, &PlanPanel::refresh);
    m_table->setRowCount(0);
    refresh();
}

void PlanPanel::refresh() {
    const int selected = selectedRow();
    const std::size_t rows = m_list ? m_list->size() : 0;
    m_table->setRowCount(static_cast<int>(rows));
    for (std::size_t i = 0; i < rows; ++i) {
        const Proposal& p = m_list->proposals()[i];
        const Vec3& at = p.device.position;
        const QStringList cells{QString::fromStdString(p.device.id), QString::fromStdString(p.floorId),
                                QStringLiteral("%1, %2, %3").arg(metres(at.x), metres(at.y), metres(at.z)),
                                QStringLiteral("%1 → %2").arg(metres(p.device.p90BeforeM), metres(p.device.p90AfterM)),
                                stateName(p.state)};
        for (int c = 0; c < cells.size(); ++c) {
            auto* item = new QTableWidgetItem(cells[c]);
            item->setToolTip(QStringLiteral("%1 %2: its floor's p90 expected accuracy before and after it, with the devices "
                                            "above it in place")
                                 .arg(p.device.beacon ? QStringLiteral("beacon") : QStringLiteral("access point"), cells[0]));
            if (p.state == ProposalState::Dropped) item->setForeground(Qt::gray);
            m_table->setItem(static_cast<int>(i), c, item);
        }
    }
    if (selected >= 0 && selected < static_cast<int>(rows)) m_table->selectRow(selected);
    updateButtons();
}

int PlanPanel::selectedRow() const {
    const QList<QTableWidgetSelectionRange> ranges = m_table->selectedRanges();
    return ranges.isEmpty() ? -1 : ranges.front().topRow();
}

void PlanPanel::updateButtons() {
    const int row = selectedRow();
    const bool valid = m_list && row >= 0 && static_cast<std::size_t>(row) < m_list->size();
    const ProposalState state = valid ? m_list->proposals()[static_cast<std::size_t>(row)].state : ProposalState::Accepted;
    m_accept->setEnabled(valid && state == ProposalState::Pending);
    m_drop->setEnabled(valid && state == ProposalState::Pending);
    m_restore->setEnabled(valid && state == ProposalState::Dropped);
}

}  // namespace libfloor::editor
