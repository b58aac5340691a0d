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

PolygonTool::PolygonTool(Target target, QObject* parent) : Tool(nameOf(target), parent), m_target(target) {}

void PolygonTool::deactivate() {
    m_points.clear();
    Tool::deactivate();
}

std::optional<Vec2> PolygonTool::anchor() const {
    if (m_points.empty()) return std::nullopt;
    return m_points.back();
}

void PolygonTool::mousePressed(const ToolEvent& event) {
    if (event.button == Qt::RightButton) {
        close();
        return;
    }
    if (event.button != Qt::LeftButton) return;
    if (m_points.size() >= 3 && distance(event.snapped, m_points.front()) < view()->pickTolerance()) {
        close();
        return;
    }
    if (!m_points.empty() && distance(event.snapped, m_points.back()) < 1e-6) return;
    m_points.push_back(event.snapped);
    updatePreview();
}

void PolygonTool::mouseMoved(const ToolEvent& event) {
    m_mouse = event.snapped;
    updatePreview();
}

void PolygonTool::mouseDoubleClicked(const ToolEvent&) { close(); }

bool PolygonTool::keyPressed(QKeyEvent* event) {
    switch (event->key()) {
    case Qt::Key_Return:
    case Qt::Key_Enter: close(); return true;
    case Qt::Key_Backspace:
        if (!m_points.empty()) m_points.pop_back();
        updatePreview();
        return true;
    case Qt::Key_Escape:
        m_points.clear();
        view()->setPreview({});
        return true;
    default: return false;
    }
}

void PolygonTool::close() {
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
    m_points.clear();
    view()->setPreview({});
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
