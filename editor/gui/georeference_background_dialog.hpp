// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Asks for the WGS-84 corners of a north-up background image (as a web map export or a site
// plan states them), to place it through the building's georeference.

#include <libfloor/model/georeference.hpp>

#include <QDialog>

class QDoubleSpinBox;

namespace libfloor::editor {

class GeoreferenceBackgroundDialog : public QDialog {
    Q_OBJECT
public:
    // Starts from the corners the background has now (or the building's origin).
    GeoreferenceBackgroundDialog(GeoPosition southWest, GeoPosition northEast, QWidget* parent = nullptr);

    GeoPosition southWest() const;
    GeoPosition northEast() const;

private:
    QDoubleSpinBox* m_southLatitude = nullptr;
    QDoubleSpinBox* m_westLongitude = nullptr;
    QDoubleSpinBox* m_northLatitude = nullptr;
    QDoubleSpinBox* m_eastLongitude = nullptr;
};

}  // namespace libfloor::editor
