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

#include <string>
#include <utility>
#include <vector>

namespace libfloor::editor {

class Document;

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

signals:
    void selectionIdsChanged();

private:
    void addBackground();
    void addFaintFloor(const std::string& floorId, const QColor& colour);
    void addElements();
    void addOverlays();
    void applySelection();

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
};

}  // namespace libfloor::editor
