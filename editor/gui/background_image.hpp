// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <libfloor/model/vec.hpp>

#include <QImage>
#include <QPainterPath>
#include <QString>

#include <optional>

namespace libfloor::editor {

// Reads a floor background: PNG or JPEG, or one page of a PDF (when the editor was built with
// Qt PDF), rendered at about `pdfPixels` on its longer side. A null image and `error` set when
// the file cannot be read.
QImage loadBackgroundImage(const QString& path, int page, QString* error, int pdfPixels = 3000);

// A DXF background (a CAD plan), drawn as lines. `lines` lie in the unit square with y down, as an
// image's pixels over its width and height, so the drawing is placed, dragged, turned and
// calibrated exactly like an image: the square is the FloorBackground's rectangle.
struct BackgroundDrawing {
    QPainterPath lines;
    std::size_t polylines = 0;
    Vec2 origin;               // metres: the bottom-left corner of the lines' extent in the drawing
    double width = 0.0;        // metres: the extent (at least 1 cm each way)
    double height = 0.0;
    QString units;             // the drawing's unit; empty: none given, drawing units taken as metres
    QString warnings;          // the reader's warnings, one a line
};

bool isDrawingBackground(const QString& path);  // a .dxf file

// Reads a DXF with libfloor's reader (libfloor/import/dxf_lines.hpp). nullopt and `error` set when
// the file cannot be read or has no lines.
std::optional<BackgroundDrawing> loadBackgroundDrawing(const QString& path, QString* error);

// The file-dialog filter for the formats this build reads.
QString backgroundFileFilter();

}  // namespace libfloor::editor
