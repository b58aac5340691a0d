// SPDX-License-Identifier: GPL-3.0-or-later
#include "gui/georeference_background_dialog.hpp"

#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>

namespace libfloor::editor {

namespace {

QDoubleSpinBox* degreesBox(QWidget* parent, const QString& name, double limit, double value) {
    auto* box = new QDoubleSpinBox(parent);
    box->setObjectName(name);
    box->setDecimals(7);  // about 1 cm
    box->setRange(-limit, limit);
    box->setSingleStep(0.00001);
    box->setSuffix(QStringLiteral("°"));
    box->setValue(value);
    return box;
}

}  // namespace

GeoreferenceBackgroundDialog::GeoreferenceBackgroundDialog(GeoPosition southWest, GeoPosition northEast, QWidget* parent)
    : QDialog(parent) {
    setWindowTitle(QStringLiteral("Place background by georeference"));
    auto* form = new QFormLayout(this);
    auto* help = new QLabel(QStringLiteral("The image must be north-up. Give the latitude and longitude (WGS-84) of its "
                                           "bottom-left and top-right corners, as a web map export or the plan states them."),
                            this);
    help->setWordWrap(true);
    form->addRow(help);
    m_southLatitude = degreesBox(this, QStringLiteral("southLatitude"), 90.0, southWest.latitude);
    m_westLongitude = degreesBox(this, QStringLiteral("westLongitude"), 180.0, southWest.longitude);
    m_northLatitude = degreesBox(this, QStringLiteral("northLatitude"), 90.0, northEast.latitude);
    m_eastLongitude = degreesBox(this, QStringLiteral("eastLongitude"), 180.0, northEast.longitude);
    form->addRow(QStringLiteral("South-west latitude"), m_southLatitude);
    form->addRow(QStringLiteral("South-west longitude"), m_westLongitude);
    form->addRow(QStringLiteral("North-east latitude"), m_northLatitude);
    form->addRow(QStringLiteral("North-east longitude"), m_eastLongitude);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    form->addRow(buttons);
}

GeoPosition GeoreferenceBackgroundDialog::southWest() const {
    return {m_southLatitude->value(), m_westLongitude->value()};
}

GeoPosition GeoreferenceBackgroundDialog::northEast() const {
    return {m_northLatitude->value(), m_eastLongitude->value()};
}

}  // namespace libfloor::editor
