// SPDX-License-Identifier: GPL-3.0-or-later
#include "gui/background_image.hpp"

#include <libfloor/import/dxf_lines.hpp>

#include <QFileInfo>
#include <QImageReader>
#include <QStringList>

#include <algorithm>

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

bool isDrawingBackground(const QString& path) { return path.endsWith(QLatin1String(".dxf"), Qt::CaseInsensitive); }

std::optional<BackgroundDrawing> loadBackgroundDrawing(const QString& path, QString* error) {
    const DxfLinesResult read = readDxfLines(path.toStdString());
    QStringList errors;
    QStringList warnings;
    const std::string name = QFileInfo(path).fileName().toStdString();
    for (const Diagnostic& d : read.diagnostics)
        (d.severity == Severity::Error ? errors : warnings) << QString::fromStdString(formatDiagnostic(d, name));
    if (!read.drawing) {
        if (error) *error = errors.isEmpty() ? QStringLiteral("The drawing %1 cannot be read.").arg(path) : errors.join('\n');
        return std::nullopt;
    }
    const DxfLineDrawing& dxf = *read.drawing;
    BackgroundDrawing drawing;
    drawing.origin = dxf.min;
    drawing.width = std::max(dxf.max.x - dxf.min.x, 0.01);
    drawing.height = std::max(dxf.max.y - dxf.min.y, 0.01);
    drawing.units = QString::fromStdString(dxf.units);
    drawing.warnings = warnings.join('\n');
    drawing.polylines = dxf.polylines.size();
    const auto square = [&](Vec2 p) {
        return QPointF((p.x - dxf.min.x) / drawing.width, 1.0 - (p.y - dxf.min.y) / drawing.height);
    };
    for (const std::vector<Vec2>& line : dxf.polylines) {
        drawing.lines.moveTo(square(line.front()));
        for (std::size_t i = 1; i < line.size(); ++i) drawing.lines.lineTo(square(line[i]));
    }
    return drawing;
}

QString backgroundFileFilter() {
#ifdef FLOOR_EDITOR_HAVE_PDF
    return QStringLiteral("Plans (*.png *.jpg *.jpeg *.pdf *.dxf)");
#else
    return QStringLiteral("Plans (*.png *.jpg *.jpeg *.dxf)");
#endif
}

}  // namespace libfloor::editor
