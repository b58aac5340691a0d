// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The drawing of one floor, rebuilt from the document whenever it changes: background, the
// floors below and above (faint), polygons, rooms, walls with doors and windows, stairs,
// elevators, points, and the overlays of the last build. Items only show the model; every
// edit goes through the document's commands. The selection is kept as element ids so that it
// survives rebuilds.

#include <QColor>
#include <QFutureWatcher>
#include <QGraphicsScene>
#include <QHash>
#include <QImage>
#include <QTransform>

#include <libfloor/geometry/wall_footprints.hpp>

#include <optional>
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

    // Draws nothing until the first rebuild(), so that a window over many floors builds only the
    // floors that are shown.
    FloorScene(Document& document, std::string floorId, QObject* parent = nullptr);
    ~FloorScene() override;

    // Floors with this many walls or more have their walls joined in a worker thread.
    static constexpr std::size_t kWallsJoinedInBackground = 300;

    const std::string& floorId() const { return m_floorId; }
    Document& document() const { return m_document; }

    void rebuild();
    // False until the first rebuild().
    bool isBuilt() const { return m_built; }
    // True while the walls show as plain quads because their joins are still being computed.
    bool wallJoinsPending() const { return m_wallsAsQuads; }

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
    // The pending devices of Build ▸ Plan… on this floor: magenta markers (circle: access point,
    // square: beacon) with their ids and p90 before → after.
    struct ProposalMarker {
        QPointF at;
        bool beacon = false;
        QString label;
    };
    void setProposalOverlay(std::vector<ProposalMarker> markers);
    const std::vector<ProposalMarker>& proposalOverlay() const { return m_proposals; }
    // The legend of the expected-accuracy overlay (the view draws it in a corner): the colour
    // scale in metres and the floor's figures; unset when the overlay is off.
    struct AccuracyLegend {
        double scaleMaxM = 10.0;
        std::vector<QColor> bar;     // the colour bar, left to right: bar[i] is the colour of scaleMaxM * (i + 0.5) / size
        std::vector<double> ticksM;  // labelled ticks, metres (the last reads "≥")
        QString figures;             // the floor's figures, "median 2.10 m, p90 4.00 m, 80.0 % within 3.00 m"
        bool stale = false;          // the document changed after the build: title() says so
        QString title() const;
    };
    void setAccuracyLegend(std::optional<AccuracyLegend> legend);
    const std::optional<AccuracyLegend>& accuracyLegend() const { return m_accuracyLegend; }
    // The colour of every heatmap-layer cell, in drawing order.
    const std::vector<std::pair<QPolygonF, QColor>>& heatmapOverlay() const { return m_heatCells; }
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
    // The joined walls of `floor` when those the scene holds are up to date with its walls, else
    // null. Starts no work: for reuse, e.g. by the plan export.
    const FloorFootprints* joinedWalls(const Floor& floor) const;

signals:
    void selectionIdsChanged();

private:
    void addBackground();
    void addFaintFloor(const std::string& floorId, const QColor& colour);
    void addElements();
    void addOverlays();
    void rebuildOverlays();
    // The joined walls of `floor` when known, else null (and they are being computed).
    const FloorFootprints* wallFootprints(const Floor& floor);
    void onFootprintsJoined();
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
    std::vector<ProposalMarker> m_proposals;
    std::optional<AccuracyLegend> m_accuracyLegend;
    bool m_showFaint = true;
    bool m_built = false;
    bool m_wallsAsQuads = false;  // the last rebuild had no joins for the walls yet
    std::vector<QGraphicsItem*> m_overlayItems;  // owned by the scene; replaced without a full rebuild
    // The wall joins of the last rebuild and the walls they were computed from.
    std::optional<FloorFootprints> m_footprints;
    std::vector<Wall> m_footprintWalls;
    double m_footprintHeight = 0.0;
    QFutureWatcher<std::pair<FloorFootprints, Floor>> m_footprintJob;
    QRectF m_contentRect;
    QRectF m_backgroundRect;
    QHash<QString, QImage> m_backgroundCache;
    QHash<QString, QPainterPath> m_drawingCache;  // DXF backgrounds as lines; empty: unreadable
    std::vector<SceneLabel> m_labels;    // items owned by the scene, rebuilt with it
    std::vector<QRectF> m_markerRects;   // point markers, which room names avoid covering
    QTransform m_labelTransform = QTransform::fromScale(20.0, 20.0);
};

}  // namespace libfloor::editor
