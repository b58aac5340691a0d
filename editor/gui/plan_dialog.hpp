// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Build ▸ Plan…: how many beacons and access points to propose and where they may be mounted
// (the options of `mapcompiler plan --add-beacons N --add-aps N --mount walls|ceiling`).

#include <libfloor/plan/device_placement.hpp>

#include <QDialog>

class QComboBox;
class QSpinBox;

namespace libfloor::editor {

class PlanDialog : public QDialog {
    Q_OBJECT
public:
    explicit PlanDialog(QWidget* parent = nullptr);

    PlacementOptions options() const;
    void setOptions(const PlacementOptions& options);

private:
    QSpinBox* m_beacons;
    QSpinBox* m_accessPoints;
    QComboBox* m_mount;
};

}  // namespace libfloor::editor
