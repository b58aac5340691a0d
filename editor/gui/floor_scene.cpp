// SPDX-License-Identifier: GPL-3.0-or-later
#include "gui/floor_scene.hpp"

#include "core/document.hpp"
#include "gui/background_image.hpp"
#include "gui/element_style.hpp"
#include "gui/label_placement.hpp"
#include "gui/plan_label.hpp"
#include "gui/scene_coordinates.hpp"
#include "gui/walk_drawing.hpp"

#include <libfloor/geometry/wall_footprints.hpp>

#include <QDir>
#include <QtConcurrent/QtConcurrentRun>
#include <QFileInfo>
#include <QGraphicsPathItem>
#include <QGraphicsPixmapItem>
#include <QGraphicsSimpleTextItem>
#include <QPainterPath>
#include <QPen>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace libfloor::editor {
namespace {

// Stacking order of the layers.
// The floors next door lie over this floor's (opaque) polygons so that their walls show, and the
// navigation mesh lies under the heatmap, walls, doors and markers so that it hides or tints none of them.
constexpr double kBackgroundZ = -100, kPolygonZ = -40, kRoomZ = -30, kFaintZ = -25, kNavMeshZ = -22,
                 kHeatmapZ = -20, kWallZ = 0, kStairZ = 5, kOpeningZ = 10, kPointZ = 20, kOverlayZ = 30,
                 kLabelZ = 40, kSelectionZ = 50;

// Label priorities: the first placed wins a contested spot.
// Walk ids come last: a walk is also told by its band, a transmitter only by its id.
constexpr int kRoomLabel = 0, kPoiLabel = 1, kAccessPointLabel = 2, kBeaconLabel = 3, kWalkLabel = 4;
// Transmitter ids show once their markers are this big on screen: a cloud of ids next to dots
// too small to see names nothing.
constexpr double kSmallestLabelledMarkerPixels = 8.0;
// Marker sizes (metres), shared by the marker drawing and the labels beside the markers.
constexpr double kMarkerRadius = 0.25;
// Proposed devices (deployment planning), as `mapcompiler plan --accuracy-svg` draws them.
const QColor kProposedColour(212, 0, 212);
constexpr double kAccessPointRadius = kMarkerRadius * 1.3, kBeaconRadius = kMarkerRadius * 1.2;

constexpr int kSelectionRole = 1;  // marks the highlight items

QPen cosmetic(const QColor& colour, double width = 1.0, Qt::PenStyle style = Qt::SolidLine) {
    QPen pen(colour, width, style);
    pen.setCosmetic(true);
    return pen;
}

QGraphicsPathItem* addShape(QGraphicsScene& scene, const QPainterPath& path, const QPen& pen, const QBrush& brush,
                           double z, const std::string& id) {
    auto* item = scene.addPath(path, pen, brush);
    item->setZValue(z);
    if (!id.empty()) item->setData(FloorScene::kIdRole, QString::fromStdString(id));
    return item;
}

QPainterPath polygonPath(const std::vector<Vec2>& points) {
    QPainterPath path;
    path.addPolygon(toScene(points));
    path.closeSubpath();
    return path;
}

QPainterPath wallQuad(const Wall& wall) {
    const Vec2 along = wall.end - wall.start;
    const double len = length(along);
    if (len <= 0.0) return {};
    const Vec2 n = perpendicularLeft(along) * (wall.thickness / 2.0 / len);
    return polygonPath({wall.start + n, wall.end + n, wall.end - n, wall.start - n});
}

// Where a room's name goes: the area centroid (the average of the corners drifts towards densely
// drawn curves), or for a room shaped so that it falls outside, the middle of the widest
// stretch of the room on the centroid's horizontal.
QPointF labelPoint(const std::vector<Vec2>& points) {
    const QPolygonF polygon = toScene(points);
    if (polygon.isEmpty()) return {};
    double area = 0.0;
    QPointF sum, average;
    for (qsizetype i = 0; i < polygon.size(); ++i) {
        const QPointF a = polygon[i], b = polygon[(i + 1) % polygon.size()];
        const double cross = a.x() * b.y() - b.x() * a.y();
        area += cross;
        sum += (a + b) * cross;
        average += a / static_cast<double>(polygon.size());
    }
    if (std::abs(area) < 1e-9) return average;
    const QPointF centroid = sum / (3.0 * area);
    if (polygon.containsPoint(centroid, Qt::OddEvenFill)) return centroid;
    std::vector<double> crossings;
    for (qsizetype i = 0; i < polygon.size(); ++i) {
        const QPointF a = polygon[i], b = polygon[(i + 1) % polygon.size()];
        if ((a.y() <= centroid.y()) != (b.y() <= centroid.y()))
            crossings.push_back(a.x() + (centroid.y() - a.y()) / (b.y() - a.y()) * (b.x() - a.x()));
    }
    std::sort(crossings.begin(), crossings.end());
    QPointF best = average;
    double widest = -1.0;
    for (std::size_t i = 0; i + 1 < crossings.size(); i += 2) {
        if (crossings[i + 1] - crossings[i] > widest) {
            widest = crossings[i + 1] - crossings[i];
            best = QPointF((crossings[i] + crossings[i + 1]) / 2.0, centroid.y());
        }
    }
    return best;
}

// A door: the opening cut into the wall, the leaf and its swing.
QPainterPath doorPath(const Wall& wall, const Door& door) {
    const Vec2 along = wall.end - wall.start;
    const double len = length(along);
    QPainterPath path;
    if (len <= 0.0) return path;
    const Vec2 u = along * (1.0 / len);
    const Vec2 n = perpendicularLeft(u);
    const Vec2 a = wall.start + u * door.offset;
    const Vec2 b = wall.start + u * (door.offset + door.width);
    const Vec2 h = n * (wall.thickness / 2.0);
    path.addPolygon(toScene(std::vector<Vec2>{a + h, b + h, b - h, a - h}));
    path.closeSubpath();
    if (door.kind == DoorKind::Swing || door.kind == DoorKind::DoubleSwing) {
        const int leaves = door.kind == DoorKind::DoubleSwing ? 2 : 1;
        const double leafWidth = door.width / leaves;
        for (int leaf = 0; leaf < leaves; ++leaf) {
            const bool atEnd = leaves == 2 ? leaf == 1 : door.hingeAtEnd;
            const Vec2 hinge = atEnd ? b : a;
            const Vec2 towards = atEnd ? u * -1.0 : u;
            const Vec2 side = door.opensLeft ? n : n * -1.0;
            const Vec2 open = hinge + side * leafWidth;
            path.moveTo(toScene(hinge + side * (wall.thickness / 2.0)));
            path.lineTo(toScene(open));
            // Quarter arc from the open leaf back to the closed position.
            const int steps = 12;
            for (int i = 0; i <= steps; ++i) {
                const double t = (std::numbers::pi / 2.0) * i / steps;
                const Vec2 p = hinge + side * (leafWidth * std::cos(t)) + towards * (leafWidth * std::sin(t));
                if (i == 0) path.moveTo(toScene(p));
                else path.lineTo(toScene(p));
            }
        }
    }
    return path;
}

QPainterPath windowPath(const Wall& wall, const Window& window) {
    const Vec2 along = wall.end - wall.start;
    const double len = length(along);
    QPainterPath path;
    if (len <= 0.0) return path;
    const Vec2 u = along * (1.0 / len);
    const Vec2 h = perpendicularLeft(u) * (wall.thickness / 2.0);
    const Vec2 a = wall.start + u * window.offset;
    const Vec2 b = wall.start + u * (window.offset + window.width);
    path.addPolygon(toScene(std::vector<Vec2>{a + h, b + h, b - h, a - h}));
    path.closeSubpath();
    path.moveTo(toScene(a));
    path.lineTo(toScene(b));
    return path;
}

QPainterPath markerPath(Vec2 at, ElementKind kind) {
    QPainterPath path;
    const QPointF c = toScene(at);
    const double r = kMarkerRadius;
    switch (kind) {
    case ElementKind::AccessPoint:  // a diamond
        path.moveTo(c + QPointF(0, -r * 1.3));
        path.lineTo(c + QPointF(r * 1.3, 0));
        path.lineTo(c + QPointF(0, r * 1.3));
        path.lineTo(c + QPointF(-r * 1.3, 0));
        path.closeSubpath();
        break;
    case ElementKind::Beacon:  // a triangle
        path.moveTo(c + QPointF(0, -r * 1.2));
        path.lineTo(c + QPointF(r * 1.1, r * 0.8));
        path.lineTo(c + QPointF(-r * 1.1, r * 0.8));
        path.closeSubpath();
        break;
    case ElementKind::GroundTruth:  // a square
        path.addRect(QRectF(c - QPointF(r, r), c + QPointF(r, r)));
        break;
    case ElementKind::Reference:
        path.addEllipse(c, r * 0.6, r * 0.6);
        break;
    default:
        path.addEllipse(c, r, r);
        break;
    }
    return path;
}

}  // namespace

FloorScene::FloorScene(Document& document, std::string floorId, QObject* parent)
    : QGraphicsScene(parent), m_document(document), m_floorId(std::move(floorId)) {
    connect(&m_footprintJob, &QFutureWatcher<std::pair<FloorFootprints, Floor>>::finished, this, &FloorScene::onFootprintsJoined);
}

FloorScene::~FloorScene() {
    // The job works on its own copy of the floor; only its result is dropped.
    m_footprintJob.disconnect(this);
}

void FloorScene::rebuild() {
    m_built = true;
    m_wallsAsQuads = false;
    clear();
    m_overlayItems.clear();
    m_labels.clear();
    m_markerRects.clear();
    m_contentRect = QRectF();
    m_backgroundRect = QRectF();
    addBackground();
    if (m_showFaint) {
        // The floors next to this one in elevation, to line up walls and stairs.
        const Building& building = m_document.building();
        const Floor* self = findFloor(building, m_floorId);
        const Floor* below = nullptr;
        const Floor* above = nullptr;
        for (const Floor& floor : building.floors) {
            if (!self || floor.id == m_floorId) continue;
            if (floor.elevation < self->elevation && (!below || floor.elevation > below->elevation)) below = &floor;
            if (floor.elevation > self->elevation && (!above || floor.elevation < above->elevation)) above = &floor;
        }
        if (below) addFaintFloor(below->id, QColor(150, 150, 150, 90));
        if (above) addFaintFloor(above->id, QColor(80, 120, 220, 70));
    }
    addElements();
    addOverlays();
    applySelection();
    layOutLabels();
    // An empty floor fits its background (a plan about to be traced), or 10 m around the origin.
    if (m_contentRect.isNull()) m_contentRect = m_backgroundRect.isNull() ? QRectF(-5, -5, 10, 10) : m_backgroundRect;
    // Room around the content so that the view can pan past the edges.
    setSceneRect(m_contentRect.adjusted(-50, -50, 50, 50));
}

void FloorScene::addBackground() {
    const Floor* floor = findFloor(m_document.building(), m_floorId);
    if (!floor || !floor->background || !floor->background->visible) return;
    const FloorBackground& background = *floor->background;
    QString path = QString::fromStdString(background.path);
    if (QFileInfo(path).isRelative() && !m_document.filePath().isEmpty())
        path = QFileInfo(m_document.filePath()).absoluteDir().filePath(path);
    if (background.width <= 0 || background.height <= 0) return;
    // Source pixels (or the drawing's unit square) → the background's rectangle in the scene.
    const auto placement = [&background](double sourceWidth, double sourceHeight) {
        QTransform transform;
        transform.translate(background.position.x, -background.position.y);
        transform.rotate(-background.rotationDeg);
        transform.translate(0, -background.height);
        transform.scale(background.width / sourceWidth, background.height / sourceHeight);
        return transform;
    };
    QGraphicsItem* item = nullptr;
    if (isDrawingBackground(path)) {
        if (!m_drawingCache.contains(path)) {
            const std::optional<BackgroundDrawing> drawing = loadBackgroundDrawing(path, nullptr);
            m_drawingCache.insert(path, drawing ? drawing->lines : QPainterPath());
        }
        const QPainterPath& lines = m_drawingCache[path];
        if (lines.isEmpty()) return;
        QPen pen(QColor(40, 40, 40));
        pen.setCosmetic(true);  // one pixel wide at any zoom and any calibration
        pen.setWidthF(1.0);
        auto* drawn = addPath(lines, pen);
        drawn->setTransform(placement(1.0, 1.0));
        item = drawn;
    } else {
        const QString key = path + '#' + QString::number(background.page);
        if (!m_backgroundCache.contains(key)) m_backgroundCache.insert(key, loadBackgroundImage(path, background.page, nullptr));
        const QImage& image = m_backgroundCache[key];
        if (image.isNull()) return;
        auto* pixmap = addPixmap(QPixmap::fromImage(image));
        pixmap->setTransform(placement(image.width(), image.height()));
        pixmap->setTransformationMode(Qt::SmoothTransformation);
        item = pixmap;
    }
    item->setOpacity(background.opacity);
    item->setZValue(kBackgroundZ);
    m_backgroundRect = item->sceneBoundingRect();
}

void FloorScene::addFaintFloor(const std::string& floorId, const QColor& colour) {
    const Floor* floor = findFloor(m_document.building(), floorId);
    if (!floor) return;
    QPainterPath path;
    for (const Wall& wall : floor->walls) path.addPath(wallQuad(wall));
    addShape(*this, path, Qt::NoPen, colour, kFaintZ, {});
}

void FloorScene::addElements() {
    const Building& building = m_document.building();
    const Floor* floor = findFloor(building, m_floorId);
    if (!floor) return;
    QRectF content;
    auto grow = [&](QGraphicsItem* item) { content = content.united(item->sceneBoundingRect()); };

    // Over a visible background the slab is only tinted, so the plan image shows through for tracing.
    const bool traced = floor->background && floor->background->visible;
    for (const FloorPolygon& polygon : floor->polygons) {
        const bool remove = polygon.role == PolygonRole::Remove;
        QColor fill = remove ? QColor(255, 255, 255, 220) : polygon.outdoor ? QColor(225, 240, 220) : kindColour(ElementKind::FloorPolygon);
        if (traced) fill.setAlpha(remove ? 90 : 60);
        grow(addShape(*this, polygonPath(polygon.points), cosmetic(remove ? QColor(200, 80, 80) : QColor(180, 170, 150), 1, remove ? Qt::DashLine : Qt::SolidLine),
                     fill, kPolygonZ + (remove ? 1 : 0), polygon.id));
    }
    for (const Room& room : floor->rooms) {
        QColor fill = kindColour(ElementKind::Room);
        fill.setAlpha(room.walkable ? 35 : 90);
        grow(addShape(*this, polygonPath(room.points), cosmetic(kindColour(ElementKind::Room)), fill, kRoomZ, room.id));
        addLabel(QString::fromStdString(room.name), labelPoint(room.points), QColor(40, 60, 100), kRoomLabel, 0.0,
                 toScene(room.points).boundingRect().size());
    }

    // Walls as libfloor joins them; a wall without a footprint (zero length, covered) as its plain quad.
    // Until a large floor's joins are ready its walls show as plain quads.
    const FloorFootprints* footprints = wallFootprints(*floor);
    m_wallsAsQuads = !footprints && !floor->walls.empty();
    std::vector<QPainterPath> wallPaths(floor->walls.size());
    for (const WallFootprint& footprint : footprints ? footprints->walls : std::vector<WallFootprint>{}) {
        if (footprint.wallIndex >= wallPaths.size()) continue;
        wallPaths[footprint.wallIndex].addPolygon(toScene(footprint.outline));
        wallPaths[footprint.wallIndex].closeSubpath();
    }
    for (std::size_t i = 0; i < floor->walls.size(); ++i) {
        const Wall& wall = floor->walls[i];
        QPainterPath path = wallPaths[i].isEmpty() ? wallQuad(wall) : wallPaths[i];
        if (path.isEmpty()) {  // zero length: a dot, so that it can still be selected and fixed
            path.addEllipse(toScene(wall.start), 0.15, 0.15);
        }
        QColor fill = wallColour(wall.material);
        if (wall.kind == WallKind::Partition || wall.kind == WallKind::Handrail) fill.setAlpha(150);
        grow(addShape(*this, path, cosmetic(fill.darker(160)), fill, kWallZ, wall.id));
        for (const Door& door : wall.doors)
            addShape(*this, doorPath(wall, door), cosmetic(kindColour(ElementKind::Door), 1.5), Qt::white, kOpeningZ, door.id);
        for (const Window& window : wall.windows)
            addShape(*this, windowPath(wall, window), cosmetic(kindColour(ElementKind::Window), 1.5),
                    QColor(200, 235, 250), kOpeningZ, window.id);
    }
    for (const PointOfInterest& poi : floor->pois) {
        auto* marker = addShape(*this, markerPath(poi.position, ElementKind::Poi), cosmetic(Qt::white), kindColour(ElementKind::Poi), kPointZ, poi.id);
        grow(marker);
        m_markerRects.push_back(marker->path().boundingRect());  // without the pen, which counts as a metre
        addLabel(QString::fromStdString(poi.name), toScene(poi.position), kindColour(ElementKind::Poi).darker(130), kPoiLabel, kMarkerRadius);
    }

    for (const Stair& stair : building.stairs) {
        const bool lower = stair.lowerFloor == m_floorId;
        if (!lower && stair.upperFloor != m_floorId) continue;
        QPainterPath path;
        for (const StairQuad& quad : stair.quads) {
            const Vec2 along = xy(quad.end) - xy(quad.start);
            const double len = length(along);
            if (len <= 0.0) continue;
            const Vec2 u = along * (1.0 / len);
            const Vec2 n = perpendicularLeft(u) * (quad.width / 2.0);
            const Vec2 s = xy(quad.start), e = xy(quad.end);
            path.addPolygon(toScene(std::vector<Vec2>{s + n, e + n, e - n, s - n}));
            path.closeSubpath();
            // Treads across sloped quads; an arrow up the centre line.
            if (quad.end.z != quad.start.z && stair.treadDepth > 0.0) {
                for (double t = stair.treadDepth; t < len; t += stair.treadDepth) {
                    path.moveTo(toScene(s + u * t + n));
                    path.lineTo(toScene(s + u * t - n));
                }
            }
            path.moveTo(toScene(s));
            path.lineTo(toScene(e));
        }
        QColor fill = kindColour(ElementKind::Stair);
        fill.setAlpha(lower ? 70 : 30);
        grow(addShape(*this, path, cosmetic(kindColour(ElementKind::Stair), 1, lower ? Qt::SolidLine : Qt::DashLine), fill, kStairZ, stair.id));
    }
    for (const Elevator& elevator : building.elevators) {
        if (std::find(elevator.floors.begin(), elevator.floors.end(), m_floorId) == elevator.floors.end()) continue;
        QPainterPath path = polygonPath(elevator.shaft);
        if (elevator.shaft.size() >= 4) {  // the usual cross through the shaft
            path.moveTo(toScene(elevator.shaft[0]));
            path.lineTo(toScene(elevator.shaft[2]));
            path.moveTo(toScene(elevator.shaft[1]));
            path.lineTo(toScene(elevator.shaft[3]));
        }
        grow(addShape(*this, path, cosmetic(kindColour(ElementKind::Elevator), 1.5), QColor(90, 90, 90, 50), kStairZ, elevator.id));
    }
    // `proposed`: suggested by deployment planning and not yet installed, outlined in magenta.
    auto addPoint = [&](const std::string& id, const std::string& floorId, Vec2 at, ElementKind kind, bool proposed = false) {
        if (floorId != m_floorId) return;
        auto* marker = addShape(*this, markerPath(at, kind), proposed ? cosmetic(kProposedColour, 2.5) : cosmetic(Qt::white),
                                kindColour(kind), kPointZ, id);
        grow(marker);
        m_markerRects.push_back(marker->path().boundingRect());  // without the pen, which counts as a metre
        // Radio transmitters carry their ids: the heatmap and the Wi-Fi diagnostics name them.
        if (kind == ElementKind::AccessPoint)
            addLabel(QString::fromStdString(id), toScene(at), kindColour(kind).darker(150), kAccessPointLabel, kAccessPointRadius);
        else if (kind == ElementKind::Beacon)
            addLabel(QString::fromStdString(id), toScene(at), kindColour(kind).darker(150), kBeaconLabel, kBeaconRadius);
    };
    for (const AccessPoint& ap : building.accessPoints)
        if (ap.position) addPoint(ap.id, ap.floor, xy(*ap.position), ElementKind::AccessPoint, ap.proposed);
    for (const Beacon& beacon : building.beacons)
        addPoint(beacon.id, beacon.floor, xy(beacon.position), ElementKind::Beacon, beacon.proposed);
    for (const ReferenceMeasurement& ref : building.references) addPoint(ref.id, ref.floor, xy(ref.position), ElementKind::Reference);
    for (const ReferenceWalk& walk : building.walks)  // over walls and doors, under the point markers
        if (walk.floor == m_floorId)
            if (QGraphicsItem* item = addWalkDrawing(*this, walk, kOpeningZ + 1)) {
                grow(item);
                addLabel(QString::fromStdString(walk.id), toScene(walk.waypoints.front().position),
                         kindColour(ElementKind::Walk).darker(140), kWalkLabel, kWalkDotRadius);
            }
    for (const GroundTruthPoint& gt : building.groundTruth) addPoint(gt.id, gt.floor, xy(gt.position), ElementKind::GroundTruth);
    m_contentRect = content;
}

const FloorFootprints* FloorScene::joinedWalls(const Floor& floor) const {
    if (m_footprints && m_footprintWalls == floor.walls && m_footprintHeight == floor.height) return &*m_footprints;
    return nullptr;
}

const FloorFootprints* FloorScene::wallFootprints(const Floor& floor) {
    // Joining the walls is the costly part of a rebuild (hundreds of milliseconds for a floor of
    // a thousand walls): only redone when the walls, or the height their footprints take,
    // changed, and for a large floor in the background so that opening and editing stay quick.
    if (const FloorFootprints* joined = joinedWalls(floor)) return joined;
    if (floor.walls.size() < kWallsJoinedInBackground) {
        m_footprints = computeWallFootprints(floor);
        m_footprintWalls = floor.walls;
        m_footprintHeight = floor.height;
        return &*m_footprints;
    }
    if (!m_footprintJob.isRunning()) {
        // On a copy: the document may change while the job runs. When it is done the scene is
        // drawn again, which starts the next job if the walls have changed in the meantime.
        Floor copy = floor;
        m_footprintJob.setFuture(QtConcurrent::run([copy = std::move(copy)] {
            return std::make_pair(computeWallFootprints(copy), copy);
        }));
    }
    return nullptr;
}

void FloorScene::onFootprintsJoined() {
    auto [footprints, floor] = m_footprintJob.result();
    m_footprints = std::move(footprints);
    m_footprintWalls = std::move(floor.walls);
    m_footprintHeight = floor.height;
    rebuild();
}

void FloorScene::addOverlays() {
    for (const auto& [polygon, colour] : m_heatCells) {
        auto* item = addPolygon(polygon, QPen(colour, 0), colour);
        item->setOpacity(0.7);
        item->setZValue(kHeatmapZ);
        m_overlayItems.push_back(item);
    }
    if (!m_navTriangles.empty()) {
        QPainterPath path;
        for (const QPolygonF& triangle : m_navTriangles) {
            path.addPolygon(triangle);
            path.closeSubpath();
        }
        m_overlayItems.push_back(addShape(*this, path, cosmetic(QColor(0, 150, 90, 110)), QColor(0, 200, 120, 40), kNavMeshZ, {}));
    }
    if (!m_gridPoints.empty()) {
        QPainterPath path;
        for (const QPointF& p : m_gridPoints) path.addRect(QRectF(p - QPointF(0.03, 0.03), QSizeF(0.06, 0.06)));
        m_overlayItems.push_back(addShape(*this, path, Qt::NoPen, QColor(0, 90, 200, 150), kNavMeshZ + 1, {}));
    }
    if (!m_route.isEmpty()) {
        QPainterPath path;
        path.addPolygon(m_route);
        m_overlayItems.push_back(addShape(*this, path, cosmetic(QColor(230, 0, 120), 4), Qt::NoBrush, kOverlayZ + 1, {}));
    }
    for (const ProposalMarker& marker : m_proposals) {
        // Hollow and dashed: a place to put a device, not one that is there.
        QPainterPath path;
        const double r = kMarkerRadius * 1.6;
        if (marker.beacon) path.addRect(QRectF(marker.at - QPointF(r, r), marker.at + QPointF(r, r)));
        else path.addEllipse(marker.at, r, r);
        m_overlayItems.push_back(addShape(*this, path, cosmetic(kProposedColour, 2.5, Qt::DashLine), QColor(212, 0, 212, 50),
                                          kOverlayZ + 2, {}));
        auto* label = addSimpleText(marker.label);
        label->setBrush(kProposedColour.darker(130));
        label->setFlag(QGraphicsItem::ItemIgnoresTransformations);
        label->setPos(marker.at + QPointF(r, -r));
        label->setZValue(kOverlayZ + 3);
        m_overlayItems.push_back(label);
    }
}

void FloorScene::rebuildOverlays() {
    // Not built yet: the first rebuild() draws them. The overlays carry no ids and no labels, so
    // the rest of the drawing stands as it is.
    if (!m_built) return;
    for (QGraphicsItem* item : m_overlayItems) {
        removeItem(item);
        delete item;
    }
    m_overlayItems.clear();
    addOverlays();
}

void FloorScene::applySelection() {
    for (QGraphicsItem* item : items())
        if (item->data(kSelectionRole).toBool()) {
            removeItem(item);
            delete item;
        }
    if (m_selected.empty()) return;
    QPainterPath highlight;
    for (QGraphicsItem* item : items()) {
        const QString id = item->data(kIdRole).toString();
        if (id.isEmpty() || std::find(m_selected.begin(), m_selected.end(), id.toStdString()) == m_selected.end()) continue;
        highlight.addPath(item->sceneTransform().map(item->shape()));
    }
    auto* item = addPath(highlight, cosmetic(selectionColour(), 2.5), QColor(255, 140, 0, 50));
    item->setZValue(kSelectionZ);
    item->setData(kSelectionRole, true);
}

void FloorScene::setSelectedIds(std::vector<std::string> ids) {
    if (ids == m_selected) return;
    m_selected = std::move(ids);
    applySelection();
    emit selectionIdsChanged();
}

std::string FloorScene::elementAt(QPointF scenePoint, double tolerance) const {
    const QRectF probe(scenePoint - QPointF(tolerance, tolerance), QSizeF(2 * tolerance, 2 * tolerance));
    for (QGraphicsItem* item : items(probe, Qt::IntersectsItemShape, Qt::DescendingOrder)) {
        const QString id = item->data(kIdRole).toString();
        if (!id.isEmpty()) return id.toStdString();
    }
    return {};
}

std::vector<std::string> FloorScene::elementsInside(const QRectF& sceneRect) const {
    std::vector<std::string> ids;
    for (QGraphicsItem* item : items(sceneRect, Qt::ContainsItemShape, Qt::AscendingOrder)) {
        const std::string id = item->data(kIdRole).toString().toStdString();
        if (!id.empty() && std::find(ids.begin(), ids.end(), id) == ids.end()) ids.push_back(id);
    }
    return ids;
}

void FloorScene::setNavMeshOverlay(std::vector<QPolygonF> triangles) {
    if (triangles.empty() && m_navTriangles.empty()) return;
    m_navTriangles = std::move(triangles);
    rebuildOverlays();
}

void FloorScene::setNavGridOverlay(std::vector<QPointF> points) {
    if (points.empty() && m_gridPoints.empty()) return;
    m_gridPoints = std::move(points);
    rebuildOverlays();
}

void FloorScene::setHeatmapOverlay(std::vector<std::pair<QPolygonF, QColor>> cells) {
    if (cells.empty() && m_heatCells.empty()) return;
    m_heatCells = std::move(cells);
    rebuildOverlays();
}

void FloorScene::setRouteOverlay(const QPolygonF& route) {
    if (route.isEmpty() && m_route.isEmpty()) return;
    m_route = route;
    rebuildOverlays();
}

void FloorScene::setProposalOverlay(std::vector<ProposalMarker> markers) {
    if (markers.empty() && m_proposals.empty()) return;
    m_proposals = std::move(markers);
    rebuildOverlays();
}

QString FloorScene::AccuracyLegend::title() const {
    return stale ? QStringLiteral("Expected accuracy (out of date: rebuild)") : QStringLiteral("Expected accuracy (RMS error bound)");
}

void FloorScene::setAccuracyLegend(std::optional<AccuracyLegend> legend) {
    m_accuracyLegend = std::move(legend);
    update();  // the legend is the views' foreground
}

void FloorScene::setShowFaintFloors(bool show) {
    if (show == m_showFaint) return;
    m_showFaint = show;
    if (m_built) rebuild();
}

QRectF FloorScene::contentRect() const { return m_contentRect; }

void FloorScene::addLabel(const QString& text, QPointF anchor, const QColor& colour, int priority, double markerRadius,
                          QSizeF area) {
    if (text.isEmpty()) return;
    auto* item = new PlanLabel(text, colour);
    item->setPos(anchor);
    item->setZValue(kLabelZ);
    addItem(item);
    m_labels.push_back({item, anchor, priority, markerRadius, area});
}

void FloorScene::setLabelTransform(const QTransform& sceneToView) {
    if (sceneToView == m_labelTransform) return;
    m_labelTransform = sceneToView;
    layOutLabels();
}

void FloorScene::layOutLabels() {
    const double pixelsPerMetre = std::hypot(m_labelTransform.m11(), m_labelTransform.m12());
    std::vector<LabelRequest> requests;
    requests.reserve(m_labels.size());
    for (const SceneLabel& label : m_labels) {
        const QSizeF size = label.item->pixelSize();
        LabelRequest request{label.anchor, size, {}, label.priority, label.area};
        const double markerPixels = 2 * label.markerRadius * pixelsPerMetre;
        if (label.markerRadius <= 0.0) {
            // A room's name: centred, else just clear of a marker on the centre, above or below.
            const double dodge = size.height() / 2 + kAccessPointRadius * pixelsPerMetre + 2;
            request.offsets = {{0, 0}, {0, -dodge}, {0, dodge}};
        } else if (label.priority == kWalkLabel) {
            // Beside the first waypoint, at any zoom (the band shows where the walk is): up and
            // right, else down and right, else up and left.
            const double dx = label.markerRadius * pixelsPerMetre + size.width() / 2 + 4;
            const double dy = label.markerRadius * pixelsPerMetre + size.height() / 2 + 2;
            request.offsets = {{dx, -dy}, {dx, dy}, {-dx, -dy}};
        } else if (label.priority >= kAccessPointLabel && markerPixels < kSmallestLabelledMarkerPixels) {
            request.offsets.clear();  // no position to take: hidden at this zoom
        } else if (label.priority == kPoiLabel) {
            request.offsets = {{0, label.markerRadius * pixelsPerMetre + size.height() / 2 + 1}};  // below the marker
        } else {
            request.offsets = {{label.markerRadius * pixelsPerMetre + size.width() / 2 + 2, 0}};  // right of the marker
        }
        requests.push_back(std::move(request));
    }
    const std::vector<LabelPlacement> placements = placeLabels(requests, m_markerRects, m_labelTransform);
    for (std::size_t i = 0; i < m_labels.size(); ++i) {
        m_labels[i].item->setVisible(placements[i].visible);
        if (placements[i].visible) m_labels[i].item->setPixelOffset(placements[i].offset);
    }
}

QStringList FloorScene::visibleLabels() const {
    QStringList texts;
    for (const SceneLabel& label : m_labels)
        if (label.item->isVisible()) texts << label.item->text();
    return texts;
}

}  // namespace libfloor::editor
