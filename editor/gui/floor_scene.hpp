// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The drawing of one floor, rebuilt from the document whenever it changes: background, the
// floors below and above (faint), polygons, rooms, walls with doors and windows, stairs,
// elevators, points, and the overlays of the last build. Items only show the model; every
// edit goes through the document's commands. The selection is kept as element ids so that it
// survives rebuilds.

#include <QGraphicsScene>
#include <QHash>
#include <QImage>
#include <QTransform>

#include <string>
#include <utility>
#include <vector>

namespace libfloor::editor {

class Document;
class PlanLabel;

class FloorScene : public QGraphicsScene {
    Q_OBJECT
public:
    static constexpr int kIdRole = 0;  // QGraphicsItem::data: the element id (QString)

    FloorScene(Document& document, std::string floorId, QObject* parent = nullptr);

    const std::string& floorId() const { return m_floorId; }
    Document& document() const { return m_document; }

    void rebuild();

    const std::vector<std::string>& selectedIds() const { return m_selected; }
    void setSelectedIds(std::vector<std::string> ids);

    // The element drawn nearest the top at a scene point (within `tolerance` metres), "" if none.
    std::string elementAt(QPointF scenePoint, double tolerance) const;
    // Elements whose drawing lies completely inside the rectangle.
    std::vector<std::string> elementsInside(const QRectF& sceneRect) const;

    // Overlays from a build (scene coordinates); empty lists remove them.
    void setNavMeshOverlay(std::vector<QPolygonF> triangles);
    void setNavGridOverlay(std::vector<QPointF> points);
    void setHeatmapOverlay(std::vector<std::pair<QPolygonF, QColor>> cells);
    void setRouteOverlay(const QPolygonF& route);
    void setShowFaintFloors(bool show);
    const std::vector<QPolygonF>& navMeshOverlay() const { return m_navTriangles; }
    const QPolygonF& routeOverlay() const { return m_route; }
    std::size_t heatmapCells() const { return m_heatCells.size(); }

    // The bounding rectangle of the floor's own content (for zoom to fit).
    QRectF contentRect() const;

    // Shows only the labels that do not cover each other at this view transform (scene to
    // pixels); the view calls it whenever its zoom changes.
    void setLabelTransform(const QTransform& sceneToView);
    // The texts of the labels shown at the current transform, in drawing order.
    QStringList visibleLabels() const;

signals:
    void selectionIdsChanged();

private:
    void addBackground();
    void addFaintFloor(const std::string& floorId, const QColor& colour);
    void addElements();
    void addOverlays();
    void applySelection();
    // A label for an element at `anchor` (scene); `markerRadius` (metres) is the size of the
    // element's marker, which the label sits beside; rooms (radius 0) sit centred and dodge
    // markers, and show while they fit `area` (the room's scene size).
    void addLabel(const QString& text, QPointF anchor, const QColor& colour, int priority, double markerRadius,
                  QSizeF area = {});
    void layOutLabels();

    struct SceneLabel {
        PlanLabel* item = nullptr;
        QPointF anchor;
        int priority = 0;
        double markerRadius = 0.0;
        QSizeF area;
    };

    Document& m_document;
    std::string m_floorId;
    std::vector<std::string> m_selected;
    std::vector<QPolygonF> m_navTriangles;
    std::vector<QPointF> m_gridPoints;
    std::vector<std::pair<QPolygonF, QColor>> m_heatCells;
    QPolygonF m_route;
    bool m_showFaint = true;
    QRectF m_contentRect;
    QRectF m_backgroundRect;
    QHash<QString, QImage> m_backgroundCache;
    std::vector<SceneLabel> m_labels;    // items owned by the scene, rebuilt with it
    std::vector<QRectF> m_markerRects;   // point markers, which room names avoid covering
    QTransform m_labelTransform = QTransform::fromScale(20.0, 20.0);
};

}  // namespace libfloor::editor
