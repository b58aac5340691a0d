// SPDX-License-Identifier: GPL-3.0-or-later
#include "gui/plan_dialog.hpp"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>

namespace libfloor::editor {

PlanDialog::PlanDialog(QWidget* parent)
    : QDialog(parent), m_beacons(new QSpinBox), m_accessPoints(new QSpinBox), m_mount(new QComboBox) {
    setWindowTitle(QStringLiteral("Plan devices"));
    setObjectName(QStringLiteral("planDialog"));
    m_beacons->setObjectName(QStringLiteral("planBeacons"));
    m_accessPoints->setObjectName(QStringLiteral("planAccessPoints"));
    m_mount->setObjectName(QStringLiteral("planMount"));
    m_beacons->setRange(0, 50);
    m_accessPoints->setRange(0, 50);
    m_beacons->setValue(1);
    m_mount->addItem(QStringLiteral("walls"), static_cast<int>(DeviceMount::Walls));
    m_mount->addItem(QStringLiteral("ceiling"), static_cast<int>(DeviceMount::Ceiling));
    auto* form = new QFormLayout(this);
    auto* about = new QLabel(QStringLiteral("Each device is placed where it most lowers its floor's p90 expected accuracy, "
                                            "with the ones chosen before it in place; beacons first, then access points."));
    about->setWordWrap(true);
    form->addRow(about);
    form->addRow(QStringLiteral("Beacons"), m_beacons);
    form->addRow(QStringLiteral("Access points"), m_accessPoints);
    form->addRow(QStringLiteral("Mount"), m_mount);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
    buttons->button(QDialogButtonBox::Ok)->setText(QStringLiteral("Plan"));
    form->addRow(buttons);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    const auto update = [this, ok = buttons->button(QDialogButtonBox::Ok)] {
        ok->setEnabled(m_beacons->value() + m_accessPoints->value() > 0);
    };
    connect(m_beacons, &QSpinBox::valueChanged, this, update);
    connect(m_accessPoints, &QSpinBox::valueChanged, this, update);
    update();
}

PlacementOptions PlanDialog::options() const {
    PlacementOptions options;
    options.beacons = m_beacons->value();
    options.accessPoints = m_accessPoints->value();
    options.mount = static_cast<DeviceMount>(m_mount->currentData().toInt());
    return options;
}

void PlanDialog::setOptions(const PlacementOptions& options) {
    m_beacons->setValue(options.beacons);
    m_accessPoints->setValue(options.accessPoints);
    m_mount->setCurrentIndex(options.mount == DeviceMount::Ceiling ? 1 : 0);
}

}  // namespace libfloor::editor
