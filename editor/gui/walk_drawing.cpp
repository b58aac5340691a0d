// SPDX-License-Identifier: GPL-3.0-or-later
#include "gui/walk_drawing.hpp"

#include "gui/element_style.hpp"
#include "gui/floor_scene.hpp"
#include "gui/scene_coordinates.hpp"

#include <QGraphicsPathItem>
#include <QPainterPath>
#include <QPainterPathStroker>
#include <QPen>

namespace libfloor::editor {
namespace {

constexpr double kBandWidth = 0.3;  // metres: wide enough to pick, narrow enough to see the plan
constexpr double kDotRadius = kWalkDotRadius;

}  // namespace

QGraphicsItem* addWalkDrawing(QGraphicsScene& scene, const ReferenceWalk& walk, double z) {
    if (walk.waypoints.empty()) return nullptr;
    QPainterPath line;
    line.moveTo(toScene(walk.waypoints.front().position));
    for (const Waypoint& w : walk.waypoints) line.lineTo(toScene(w.position));
    // A stroked outline, not the open polyline itself: the polyline's implicit closing would
    // make the area between its ends pickable.
    QPainterPathStroker stroker;
    stroker.setWidth(kBandWidth);
    stroker.setCapStyle(Qt::RoundCap);
    stroker.setJoinStyle(Qt::RoundJoin);
    QPainterPath shape = stroker.createStroke(line);
    for (const Waypoint& w : walk.waypoints) shape.addEllipse(toScene(w.position), kDotRadius, kDotRadius);
    shape.setFillRule(Qt::WindingFill);
    shape = shape.simplified();

    const QColor colour = kindColour(ElementKind::Walk);
    QColor band = colour;
    band.setAlpha(80);
    auto* item = scene.addPath(shape, Qt::NoPen, band);
    item->setZValue(z);
    item->setData(FloorScene::kIdRole, QString::fromStdString(walk.id));

    QPen centre(colour, 1.2, Qt::DashLine);
    centre.setCosmetic(true);
    scene.addPath(line, centre, Qt::NoBrush)->setZValue(z + 0.1);
    QPainterPath dots;
    for (const Waypoint& w : walk.waypoints) dots.addEllipse(toScene(w.position), kDotRadius * 0.6, kDotRadius * 0.6);
    scene.addPath(dots, Qt::NoPen, colour)->setZValue(z + 0.2);
    return item;
}

}  // namespace libfloor::editor
