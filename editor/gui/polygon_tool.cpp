// SPDX-License-Identifier: GPL-3.0-or-later
#include "gui/polygon_tool.hpp"

#include "core/document.hpp"
#include "core/document_edits.hpp"
#include "gui/floor_scene.hpp"
#include "gui/floor_view.hpp"
#include "gui/scene_coordinates.hpp"

#include <QKeyEvent>

namespace libfloor::editor {
namespace {

QString nameOf(PolygonTool::Target target) {
    switch (target) {
    case PolygonTool::Target::FloorArea: return QStringLiteral("Floor area");
    case PolygonTool::Target::FloorCutout: return QStringLiteral("Floor cut-out");
    case PolygonTool::Target::Room: return QStringLiteral("Room");
    case PolygonTool::Target::Elevator: return QStringLiteral("Elevator");
    }
    return {};
}

}  // namespace

PolygonTool::PolygonTool(Target target, QObject* parent) : PointChainTool(nameOf(target), parent), m_target(target) {}

bool PolygonTool::finishesAt(Vec2 point) const {
    return m_points.size() >= 3 && distance(point, m_points.front()) < view()->pickTolerance();
}

void PolygonTool::finish() {
    if (m_points.size() < 3) {
        if (!m_points.empty()) emit status(QStringLiteral("%1: a polygon needs at least three points").arg(name()));
        return;
    }
    FloorScene* scene = view()->floorScene();
    Document& document = scene->document();
    QString error;
    switch (m_target) {
    case Target::FloorArea:
    case Target::FloorCutout: {
        FloorPolygon polygon;
        polygon.role = m_target == Target::FloorArea ? PolygonRole::Add : PolygonRole::Remove;
        polygon.points = m_points;
        error = addElement(document, polygon, scene->floorId());
        break;
    }
    case Target::Room: {
        Room room;
        room.points = m_points;
        error = addElement(document, room, scene->floorId());
        break;
    }
    case Target::Elevator: {
        Elevator elevator;
        elevator.shaft = m_points;
        elevator.floors = {scene->floorId()};
        error = addElement(document, elevator, {});
        break;
    }
    }
    dropChain();
    emit status(error.isEmpty() ? QStringLiteral("%1 added").arg(name()) : error);
}

void PolygonTool::updatePreview() {
    if (!view()) return;
    if (m_points.empty()) {
        view()->setPreview({});
        return;
    }
    QPolygonF polygon = toScene(m_points);
    polygon << toScene(m_mouse);
    QPainterPath path;
    path.addPolygon(polygon);
    path.closeSubpath();
    view()->setPreview(path);
}

}  // namespace libfloor::editor
