// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QImage>
#include <QString>

namespace libfloor::editor {

// Reads a floor background: PNG or JPEG, or one page of a PDF (when the editor was built with
// Qt PDF), rendered at about `pdfPixels` on its longer side. A null image and `error` set when
// the file cannot be read.
QImage loadBackgroundImage(const QString& path, int page, QString* error, int pdfPixels = 3000);

// The file-dialog filter for the formats this build reads.
QString backgroundFileFilter();

}  // namespace libfloor::editor
