// SPDX-License-Identifier: GPL-3.0-or-later
#include "gui/background_image.hpp"

#include <QFileInfo>
#include <QImageReader>

#ifdef FLOOR_EDITOR_HAVE_PDF
#include <QPdfDocument>
#endif

namespace libfloor::editor {

QImage loadBackgroundImage(const QString& path, int page, QString* error, int pdfPixels) {
    if (!QFileInfo::exists(path)) {
        if (error) *error = QStringLiteral("The background %1 does not exist.").arg(path);
        return {};
    }
    if (path.endsWith(QLatin1String(".pdf"), Qt::CaseInsensitive)) {
#ifdef FLOOR_EDITOR_HAVE_PDF
        QPdfDocument pdf;
        if (pdf.load(path) != QPdfDocument::Error::None) {
            if (error) *error = QStringLiteral("The PDF %1 cannot be read.").arg(path);
            return {};
        }
        if (page < 0 || page >= pdf.pageCount()) {
            if (error) *error = QStringLiteral("The PDF %1 has no page %2 (it has %3).").arg(path).arg(page + 1).arg(pdf.pageCount());
            return {};
        }
        const QSizeF points = pdf.pagePointSize(page);
        const double scale = pdfPixels / std::max(points.width(), points.height());
        QImage image = pdf.render(page, (points * scale).toSize());
        if (image.isNull() && error) *error = QStringLiteral("Page %1 of %2 cannot be rendered.").arg(page + 1).arg(path);
        return image;
#else
        Q_UNUSED(page);
        Q_UNUSED(pdfPixels);
        if (error) *error = QStringLiteral("This build of the editor has no PDF support (Qt PDF was not found).");
        return {};
#endif
    }
    QImageReader reader(path);
    QImage image = reader.read();
    if (image.isNull() && error) *error = QStringLiteral("The image %1 cannot be read: %2").arg(path, reader.errorString());
    return image;
}

QString backgroundFileFilter() {
#ifdef FLOOR_EDITOR_HAVE_PDF
    return QStringLiteral("Plans (*.png *.jpg *.jpeg *.pdf)");
#else
    return QStringLiteral("Images (*.png *.jpg *.jpeg)");
#endif
}

}  // namespace libfloor::editor
