// SPDX-License-Identifier: GPL-3.0-or-later
#include "gui/select_tool.hpp"

#include "core/document.hpp"
#include "core/document_edits.hpp"
#include "core/element_store.hpp"
#include "core/element_transform.hpp"
#include "gui/floor_scene.hpp"
#include "gui/floor_view.hpp"
#include "gui/scene_coordinates.hpp"

#include <QKeyEvent>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace libfloor::editor {
namespace {

Vec2 selectionCentre(const Building& building, const std::vector<std::string>& ids) {
    Vec2 low{1e300, 1e300}, high{-1e300, -1e300};
    for (const std::string& id : ids) {
        const auto placed = findElement(building, id);
        if (!placed) continue;
        for (Vec2 p : outlinePoints(building, placed->value)) {
            low = {std::min(low.x, p.x), std::min(low.y, p.y)};
            high = {std::max(high.x, p.x), std::max(high.y, p.y)};
        }
    }
    return low.x > high.x ? Vec2{} : (low + high) * 0.5;
}

// The corners a vertex drag can move, in order: wall start and end, polygon points.
std::vector<Vec2> cornersOf(const ElementValue& value) {
    if (const auto* wall = std::get_if<Wall>(&value)) return {wall->start, wall->end};
    if (const auto* polygon = std::get_if<FloorPolygon>(&value)) return polygon->points;
    if (const auto* room = std::get_if<Room>(&value)) return room->points;
    if (const auto* elevator = std::get_if<Elevator>(&value)) return elevator->shaft;
    if (const auto* walk = std::get_if<ReferenceWalk>(&value)) {  // its waypoints; times stay
        std::vector<Vec2> points;
        for (const Waypoint& w : walk->waypoints) points.push_back(w.position);
        return points;
    }
    return {};
}

ElementValue withCorner(ElementValue value, std::size_t corner, Vec2 point) {
    if (auto* wall = std::get_if<Wall>(&value)) (corner == 0 ? wall->start : wall->end) = point;
    else if (auto* polygon = std::get_if<FloorPolygon>(&value)) polygon->points[corner] = point;
    else if (auto* room = std::get_if<Room>(&value)) room->points[corner] = point;
    else if (auto* elevator = std::get_if<Elevator>(&value)) elevator->shaft[corner] = point;
    else if (auto* walk = std::get_if<ReferenceWalk>(&value)) walk->waypoints[corner].position = point;
    return value;
}

}  // namespace

void SelectTool::mousePressed(const ToolEvent& event) {
    if (event.button != Qt::LeftButton) return;
    FloorScene* scene = view()->floorScene();
    m_pressRaw = event.raw;
    m_last = event.snapped;
    m_moved = false;
    std::vector<std::string> selection = scene->selectedIds();
    if (selection.size() == 1 && !(event.modifiers & (Qt::ShiftModifier | Qt::AltModifier))) {
        if (const auto placed = findElement(scene->document().building(), selection.front())) {
            const std::vector<Vec2> corners = cornersOf(placed->value);
            for (std::size_t i = 0; i < corners.size(); ++i) {
                if (distance(corners[i], event.raw) > view()->pickTolerance() * 1.5) continue;
                m_mode = Mode::Vertex;
                m_vertex = i;
                return;
            }
        }
    }
    const std::string hit = scene->elementAt(toScene(event.raw), view()->pickTolerance());
    const bool shift = event.modifiers & Qt::ShiftModifier;
    const bool hitSelected = !hit.empty() && std::find(selection.begin(), selection.end(), hit) != selection.end();
    // Rooms and floor polygons cover the floor: dragging on one draws a box, clicking selects it.
    bool area = false;
    if (!hit.empty() && !hitSelected && !(event.modifiers & Qt::AltModifier))
        if (const auto placed = findElement(scene->document().building(), hit))
            area = kindOf(placed->value) == ElementKind::Room || kindOf(placed->value) == ElementKind::FloorPolygon;
    m_pressedArea = area ? hit : std::string{};
    if (hit.empty() || area) {
        m_mode = Mode::Box;
        m_pressSelection = shift ? selection : std::vector<std::string>{};
        if (!shift && !area) scene->setSelectedIds({});
        return;
    }
    if (shift) {
        if (hitSelected) selection.erase(std::find(selection.begin(), selection.end(), hit));
        else selection.push_back(hit);
        scene->setSelectedIds(selection);
        m_mode = Mode::Idle;
        return;
    }
    if (!hitSelected) scene->setSelectedIds({hit});
    if (event.modifiers & Qt::AltModifier) {
        m_mode = Mode::Rotate;
        m_centre = selectionCentre(scene->document().building(), scene->selectedIds());
        m_lastAngle = 0.0;
    } else {
        m_mode = Mode::Move;
        m_last = event.snapped;  // moves go by differences of snapped points: grid steps
    }
}

void SelectTool::mouseMoved(const ToolEvent& event) {
    FloorScene* scene = view()->floorScene();
    switch (m_mode) {
    case Mode::Box: {
        QPainterPath path;
        path.addRect(QRectF(toScene(m_pressRaw), toScene(event.raw)).normalized());
        view()->setPreview(path);
        break;
    }
    case Mode::Move: {
        const Vec2 target = (event.modifiers & Qt::ControlModifier) ? event.raw : event.snapped;
        const Vec2 delta = target - m_last;
        if (length(delta) < 1e-9) break;
        const QString error = moveElements(scene->document(), scene->selectedIds(), delta, m_moved);
        if (!error.isEmpty()) {
            emit status(error);
            m_mode = Mode::Idle;
            break;
        }
        m_moved = true;
        m_last = target;
        emit status(QStringLiteral("Moved by %1, %2 m").arg(target.x - m_pressRaw.x, 0, 'f', 2).arg(target.y - m_pressRaw.y, 0, 'f', 2));
        break;
    }
    case Mode::Rotate: {
        const Vec2 a = m_pressRaw - m_centre, b = event.raw - m_centre;
        double angle = std::atan2(cross(a, b), dot(a, b)) * 180.0 / std::numbers::pi;
        if (!(event.modifiers & Qt::ControlModifier)) angle = std::round(angle / 15.0) * 15.0;
        const double step = angle - m_lastAngle;
        if (std::abs(step) < 1e-9) break;
        rotateElements(scene->document(), scene->selectedIds(), step, m_centre, m_moved);
        m_moved = true;
        m_lastAngle = angle;
        emit status(QStringLiteral("Rotated by %1°").arg(angle));
        break;
    }
    case Mode::Vertex: {
        const auto placed = findElement(scene->document().building(), scene->selectedIds().front());
        if (!placed) break;
        const Vec2 target = (event.modifiers & Qt::ControlModifier) ? event.raw : event.snapped;
        const ElementValue changed = withCorner(placed->value, m_vertex, target);
        if (changed == placed->value) break;
        replaceElement(scene->document(), changed, QStringLiteral("Move corner"), m_moved);
        m_moved = true;
        emit status(QStringLiteral("Corner at %1, %2").arg(target.x, 0, 'f', 2).arg(target.y, 0, 'f', 2));
        break;
    }
    case Mode::Idle: break;
    }
}

void SelectTool::mouseReleased(const ToolEvent& event) {
    if (m_mode == Mode::Box) {
        FloorScene* scene = view()->floorScene();
        std::vector<std::string> selection = m_pressSelection;
        const bool dragged = length(event.raw - m_pressRaw) > view()->pickTolerance();
        if (!dragged && !m_pressedArea.empty()) {  // a click on a room or floor polygon
            if (std::find(selection.begin(), selection.end(), m_pressedArea) == selection.end()) selection.push_back(m_pressedArea);
            scene->setSelectedIds(selection);
            view()->setPreview({});
            m_mode = Mode::Idle;
            return;
        }
        for (const std::string& id : scene->elementsInside(QRectF(toScene(m_pressRaw), toScene(event.raw)).normalized()))
            if (std::find(selection.begin(), selection.end(), id) == selection.end()) selection.push_back(id);
        scene->setSelectedIds(selection);
        view()->setPreview({});
    }
    m_mode = Mode::Idle;
}

bool SelectTool::keyPressed(QKeyEvent* event) {
    FloorScene* scene = view() ? view()->floorScene() : nullptr;
    if (!scene || scene->selectedIds().empty()) return false;
    const double step = 0.1;
    Vec2 delta;
    switch (event->key()) {
    case Qt::Key_Left: delta = {-step, 0}; break;
    case Qt::Key_Right: delta = {step, 0}; break;
    case Qt::Key_Up: delta = {0, step}; break;
    case Qt::Key_Down: delta = {0, -step}; break;
    case Qt::Key_Escape: scene->setSelectedIds({}); return true;
    default: return false;
    }
    const QString error = moveElements(scene->document(), scene->selectedIds(), delta);
    if (!error.isEmpty()) emit status(error);
    return true;
}

}  // namespace libfloor::editor
