// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The view of one floor: zoom with the wheel (about the mouse), pan with the middle button
// (or Space + drag), a metric grid and a scale bar, and the active tool's rubber lines.

#include "gui/floor_scene.hpp"
#include "gui/snapping.hpp"
#include "gui/tool.hpp"

#include <QGraphicsView>
#include <QPainterPath>

#include <optional>

namespace libfloor::editor {

class Document;
class FloorScene;

class FloorView : public QGraphicsView {
    Q_OBJECT
public:
    FloorView(FloorScene* scene, SnapSettings* snapSettings, QWidget* parent = nullptr);

    FloorScene* floorScene() const { return m_scene; }
    Document& document() const;

    void setTool(Tool* tool);
    Tool* tool() const { return m_tool; }

    // Rubber lines of the tool, scene coordinates; cleared with an empty path.
    void setPreview(const QPainterPath& path);
    // Pick radius in metres at the current zoom.
    double pickTolerance() const;
    // Pixels per metre.
    double zoomFactor() const;

    void zoomBy(double factor);
    // Fits the floor's content, with room for the scale bar below it.
    void zoomToFit();
    // Fits now and after every resize of the view (the window and its docks settling, scroll
    // bars coming and going) until the user zooms or pans.
    void fitUntilUserZooms();

    // The point a view-relative position maps to, snapped for the active tool.
    Vec2 snappedAt(QPoint viewPosition, Qt::KeyboardModifiers modifiers) const;

protected:
    void wheelEvent(QWheelEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void keyReleaseEvent(QKeyEvent* event) override;
    void drawBackground(QPainter* painter, const QRectF& rect) override;
    void drawForeground(QPainter* painter, const QRectF& rect) override;
    void resizeEvent(QResizeEvent* event) override;

private:
    ToolEvent makeEvent(QMouseEvent* event) const;
    void drawAccuracyLegend(QPainter* painter, const FloorScene::AccuracyLegend& legend);

    FloorScene* m_scene;
    SnapSettings* m_snap;
    Tool* m_tool = nullptr;
    QPainterPath m_preview;
    std::optional<QPointF> m_snapMarker;  // scene point of the last snap
    bool m_panning = false;
    bool m_spaceHeld = false;
    bool m_autoFit = false;
    QPoint m_panOrigin;
};

}  // namespace libfloor::editor
