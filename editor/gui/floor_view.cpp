// SPDX-License-Identifier: GPL-3.0-or-later
#include "gui/floor_view.hpp"

#include "core/document.hpp"
#include "core/element_properties.hpp"
#include "gui/floor_scene.hpp"
#include "gui/scene_coordinates.hpp"
#include "gui/tool.hpp"

#include <libfloor/io/number_format.hpp>

#include <QFontMetricsF>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QScrollBar>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

namespace libfloor::editor {
namespace {

constexpr double kPickPixels = 6.0;
// Fit margins (pixels): all round, and at the bottom the scale bar's plate.
constexpr double kFitMarginPixels = 12.0;
constexpr double kScaleBarPixels = 36.0;

// A "nice" length (1, 2 or 5 times a power of ten) close to `metres`.
double niceLength(double metres) {
    const double power = std::pow(10.0, std::floor(std::log10(metres)));
    const double f = metres / power;
    return (f < 1.5 ? 1.0 : f < 3.5 ? 2.0 : f < 7.5 ? 5.0 : 10.0) * power;
}

}  // namespace

void Tool::deactivate() {
    if (m_view) m_view->setPreview({});
    m_view = nullptr;
}

FloorView::FloorView(FloorScene* scene, SnapSettings* snapSettings, QWidget* parent)
    : QGraphicsView(scene, parent), m_scene(scene), m_snap(snapSettings) {
    setRenderHint(QPainter::Antialiasing);
    setOptimizationFlags(QGraphicsView::DontAdjustForAntialiasing);
    setViewportUpdateMode(QGraphicsView::FullViewportUpdate);
    setTransformationAnchor(QGraphicsView::AnchorUnderMouse);
    setMouseTracking(true);
    setBackgroundBrush(QColor(250, 250, 250));
    scale(20.0, 20.0);  // 20 pixels per metre until zoomToFit
    m_scene->setLabelTransform(transform());
}

Document& FloorView::document() const { return m_scene->document(); }

void FloorView::setTool(Tool* tool) {
    if (m_tool == tool) return;
    if (m_tool) m_tool->deactivate();
    m_tool = tool;
    if (m_tool) m_tool->activate(this);
    setPreview({});
}

void FloorView::setPreview(const QPainterPath& path) {
    m_preview = path;
    viewport()->update();
}

double FloorView::zoomFactor() const { return transform().m11(); }
double FloorView::pickTolerance() const { return kPickPixels / zoomFactor(); }

void FloorView::zoomBy(double factor) {
    const double next = zoomFactor() * factor;
    if (next < 0.2 || next > 2000.0) return;
    m_autoFit = false;
    scale(factor, factor);
    m_scene->setLabelTransform(transform());
}

void FloorView::zoomToFit() {
    const QRectF content = m_scene->contentRect();
    if (content.isEmpty()) return;
    // By hand rather than fitInView: the bottom band is the scale bar's, which would cover the
    // plan's lowest edge.
    const QRectF viewport = this->viewport()->rect();
    const double width = viewport.width() - 2 * kFitMarginPixels;
    const double height = viewport.height() - kFitMarginPixels - kScaleBarPixels;
    if (width <= 0 || height <= 0) return;
    const double pixelsPerMetre = std::clamp(std::min(width / content.width(), height / content.height()), 0.2, 2000.0);
    setTransform(QTransform::fromScale(pixelsPerMetre, pixelsPerMetre));
    // The content's centre sits in the middle of the band above the scale bar.
    centerOn(content.center() + QPointF(0, (kScaleBarPixels - kFitMarginPixels) / 2 / pixelsPerMetre));
    m_scene->setLabelTransform(transform());
}

void FloorView::fitUntilUserZooms() {
    m_autoFit = true;
    zoomToFit();
}

void FloorView::resizeEvent(QResizeEvent* event) {
    QGraphicsView::resizeEvent(event);
    if (m_autoFit) zoomToFit();
}

Vec2 FloorView::snappedAt(QPoint viewPosition, Qt::KeyboardModifiers modifiers) const {
    const Vec2 raw = fromScene(mapToScene(viewPosition));
    if ((modifiers & Qt::ControlModifier) || !m_tool || !m_tool->wantsSnapping()) return raw;
    return snapPoint(m_scene->document().building(), m_scene->floorId(), raw, pickTolerance() * 1.5, *m_snap,
                     m_tool->anchor(), m_scene->selectedIds())
        .point;
}

ToolEvent FloorView::makeEvent(QMouseEvent* event) const {
    ToolEvent e;
    e.raw = fromScene(mapToScene(event->position().toPoint()));
    e.snapped = snappedAt(event->position().toPoint(), event->modifiers());
    e.button = event->button();
    e.modifiers = event->modifiers();
    return e;
}

void FloorView::wheelEvent(QWheelEvent* event) {
    const double steps = event->angleDelta().y() / 120.0;
    zoomBy(std::pow(1.2, steps));
    event->accept();
}

void FloorView::mousePressEvent(QMouseEvent* event) {
    if (event->button() == Qt::MiddleButton || (m_spaceHeld && event->button() == Qt::LeftButton)) {
        m_panning = true;
        m_autoFit = false;
        m_panOrigin = event->position().toPoint();
        setCursor(Qt::ClosedHandCursor);
        return;
    }
    if (m_tool) m_tool->mousePressed(makeEvent(event));
}

void FloorView::mouseMoveEvent(QMouseEvent* event) {
    if (m_panning) {
        const QPoint delta = event->position().toPoint() - m_panOrigin;
        m_panOrigin = event->position().toPoint();
        horizontalScrollBar()->setValue(horizontalScrollBar()->value() - delta.x());
        verticalScrollBar()->setValue(verticalScrollBar()->value() - delta.y());
        return;
    }
    const ToolEvent e = makeEvent(event);
    m_snapMarker = toScene(e.snapped);
    if (m_tool) m_tool->mouseMoved(e);
    viewport()->update();
}

void FloorView::mouseReleaseEvent(QMouseEvent* event) {
    if (m_panning) {
        m_panning = false;
        unsetCursor();
        return;
    }
    if (m_tool) m_tool->mouseReleased(makeEvent(event));
}

void FloorView::mouseDoubleClickEvent(QMouseEvent* event) {
    if (m_tool) m_tool->mouseDoubleClicked(makeEvent(event));
}

void FloorView::keyPressEvent(QKeyEvent* event) {
    if (event->key() == Qt::Key_Space && !event->isAutoRepeat()) {
        m_spaceHeld = true;
        return;
    }
    if (m_tool && m_tool->keyPressed(event)) return;
    QGraphicsView::keyPressEvent(event);
}

void FloorView::keyReleaseEvent(QKeyEvent* event) {
    if (event->key() == Qt::Key_Space && !event->isAutoRepeat()) m_spaceHeld = false;
    QGraphicsView::keyReleaseEvent(event);
}

void FloorView::drawBackground(QPainter* painter, const QRectF& rect) {
    QGraphicsView::drawBackground(painter, rect);
    // Minor lines about every 12 pixels or more, major lines every 5 or 10 minor ones.
    const double minor = niceLength(12.0 / zoomFactor());
    const double leading = minor / std::pow(10.0, std::floor(std::log10(minor) + 1e-9));
    const double major = minor * (leading > 4.0 ? 2.0 : 5.0);  // 0.1→0.5, 0.2→1, 0.5→1, 1→5
    auto drawLines = [&](double step, const QColor& colour) {
        QPen pen(colour, 0);
        painter->setPen(pen);
        for (double x = std::floor(rect.left() / step) * step; x <= rect.right(); x += step)
            painter->drawLine(QPointF(x, rect.top()), QPointF(x, rect.bottom()));
        for (double y = std::floor(rect.top() / step) * step; y <= rect.bottom(); y += step)
            painter->drawLine(QPointF(rect.left(), y), QPointF(rect.right(), y));
    };
    drawLines(minor, QColor(235, 235, 235));
    drawLines(major, QColor(215, 215, 215));
    QPen axis(QColor(200, 120, 120), 0);
    painter->setPen(axis);
    painter->drawLine(QPointF(rect.left(), 0), QPointF(rect.right(), 0));
    painter->drawLine(QPointF(0, rect.top()), QPointF(0, rect.bottom()));
}

void FloorView::drawForeground(QPainter* painter, const QRectF& rect) {
    Q_UNUSED(rect);
    if (!m_preview.isEmpty()) {
        QPen pen(QColor(0, 120, 255), 2);
        pen.setCosmetic(true);
        painter->setPen(pen);
        painter->setBrush(QColor(0, 120, 255, 30));
        painter->drawPath(m_preview);
    }
    if (m_snapMarker && m_tool && m_tool->wantsSnapping() && m_tool->showsSnapMarker()) {
        const double r = 4.0 / zoomFactor();
        QPen pen(QColor(255, 80, 0), 1.5);
        pen.setCosmetic(true);
        painter->setPen(pen);
        painter->setBrush(Qt::NoBrush);
        painter->drawRect(QRectF(*m_snapMarker - QPointF(r, r), QSizeF(2 * r, 2 * r)));
    }
    // Scale bar in the bottom-left corner, in pixels.
    painter->save();
    painter->resetTransform();
    const double metres = niceLength(120.0 / zoomFactor());
    const double pixels = metres * zoomFactor();
    const QPointF origin(16, viewport()->height() - 20);
    // On a light plate, so that the bar stays readable over a plan that reaches the corner.
    painter->setPen(Qt::NoPen);
    painter->setBrush(QColor(255, 255, 255, 200));
    painter->drawRoundedRect(QRectF(origin + QPointF(-6, -24), QSizeF(pixels + 12, 30)), 3, 3);
    painter->setBrush(Qt::NoBrush);
    painter->setPen(QPen(Qt::black, 2));
    painter->drawLine(origin, origin + QPointF(pixels, 0));
    painter->drawLine(origin, origin + QPointF(0, -6));
    painter->drawLine(origin + QPointF(pixels, 0), origin + QPointF(pixels, -6));
    painter->drawText(origin + QPointF(0, -9), QStringLiteral("%1 m").arg(QString::fromStdString(formatNumber(metres))));
    painter->restore();
    if (const auto& legend = m_scene->accuracyLegend()) drawAccuracyLegend(painter, *legend);
}

// The expected-accuracy overlay's legend, top right on a light plate: the colour bar with its
// ticks in metres (the last one "≥") and the floor's figures.
void FloorView::drawAccuracyLegend(QPainter* painter, const FloorScene::AccuracyLegend& legend) {
    if (legend.bar.empty() || legend.scaleMaxM <= 0.0) return;
    painter->save();
    painter->resetTransform();
    constexpr double barWidth = 240.0, barHeight = 12.0;
    const QFontMetricsF metrics(painter->font());
    const double width = std::max({barWidth + 40.0, metrics.horizontalAdvance(legend.figures) + 16.0,
                                   metrics.horizontalAdvance(legend.title()) + 16.0});
    const QPointF origin(viewport()->width() - width - 12.0, 12.0);
    painter->setPen(Qt::NoPen);
    painter->setBrush(QColor(255, 255, 255, 220));
    painter->drawRoundedRect(QRectF(origin, QSizeF(width, 78)), 3, 3);
    // Out of date: the title says so in dark red and the bar and figures are greyed like the cells.
    painter->setPen(legend.stale ? QColor(160, 0, 0) : QColor(Qt::black));
    painter->drawText(origin + QPointF(8, 16), legend.title());
    if (legend.stale) painter->setOpacity(0.5);
    const QPointF bar = origin + QPointF(20, 24);
    const double step = barWidth / static_cast<double>(legend.bar.size());
    for (std::size_t i = 0; i < legend.bar.size(); ++i)
        painter->fillRect(QRectF(bar + QPointF(step * static_cast<double>(i), 0), QSizeF(step + 0.5, barHeight)), legend.bar[i]);
    painter->setPen(QPen(Qt::black, 1));
    for (std::size_t i = 0; i < legend.ticksM.size(); ++i) {
        const double x = bar.x() + barWidth * legend.ticksM[i] / legend.scaleMaxM;
        painter->drawLine(QPointF(x, bar.y() + barHeight), QPointF(x, bar.y() + barHeight + 3));
        const QString text = QStringLiteral("%1%2 m").arg(i + 1 == legend.ticksM.size() ? QStringLiteral("≥ ") : QString(),
                                                          QString::fromStdString(libfloor::formatNumber(legend.ticksM[i], 1, TrailingZeros::Trim)));
        painter->drawText(QPointF(x - metrics.horizontalAdvance(text) / 2, bar.y() + barHeight + 15), text);
    }
    painter->drawText(origin + QPointF(8, 70), legend.figures);
    painter->restore();
}

}  // namespace libfloor::editor
