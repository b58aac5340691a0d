// SPDX-License-Identifier: GPL-3.0-or-later
#include "gui/walk_tool.hpp"

#include "core/document_edits.hpp"
#include "gui/floor_scene.hpp"
#include "gui/floor_view.hpp"
#include "gui/scene_coordinates.hpp"

#include <QKeyEvent>
#include <QPainterPath>

#include <cmath>

namespace libfloor::editor {

std::vector<Waypoint> timedWaypoints(const std::vector<Vec2>& points, double speed) {
    std::vector<Waypoint> waypoints;
    double metres = 0.0;
    for (std::size_t i = 0; i < points.size(); ++i) {
        if (i > 0) metres += distance(points[i - 1], points[i]);
        auto timeMs = static_cast<std::int64_t>(std::llround(metres / speed * 1000.0));
        // The format wants strictly ascending times, also for points a millimetre apart.
        if (!waypoints.empty() && timeMs <= waypoints.back().timeMs) timeMs = waypoints.back().timeMs + 1;
        waypoints.push_back({timeMs, points[i]});
    }
    return waypoints;
}

WalkTool::WalkTool(const DrawDefaults& defaults, QObject* parent)
    : Tool(QStringLiteral("walk"), parent), m_defaults(defaults) {}

void WalkTool::deactivate() {
    m_points.clear();
    Tool::deactivate();
}

std::optional<Vec2> WalkTool::anchor() const {
    if (m_points.empty()) return std::nullopt;
    return m_points.back();
}

void WalkTool::mousePressed(const ToolEvent& event) {
    if (event.button == Qt::RightButton) {
        finish();
        return;
    }
    if (event.button != Qt::LeftButton) return;
    if (!m_points.empty() && distance(event.snapped, m_points.back()) < 1e-6) return;
    m_points.push_back(event.snapped);
    updatePreview();
}

void WalkTool::mouseMoved(const ToolEvent& event) {
    m_mouse = event.snapped;
    updatePreview();
}

void WalkTool::mouseDoubleClicked(const ToolEvent&) { finish(); }

bool WalkTool::keyPressed(QKeyEvent* event) {
    switch (event->key()) {
    case Qt::Key_Return:
    case Qt::Key_Enter: finish(); return true;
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

void WalkTool::finish() {
    if (m_points.size() < 2) {
        if (!m_points.empty()) emit status(QStringLiteral("walk: a walk needs at least two waypoints"));
        return;
    }
    FloorScene* scene = view()->floorScene();
    ReferenceWalk walk;
    walk.floor = scene->floorId();
    walk.phoneHeight = m_defaults.phoneHeight;
    walk.waypoints = timedWaypoints(m_points, kWalkingSpeed);
    std::string added;
    const QString error = addElement(scene->document(), walk, {}, &added);
    m_points.clear();
    view()->setPreview({});
    if (error.isEmpty()) scene->setSelectedIds({added});
    emit status(error.isEmpty() ? QStringLiteral("walk %1 added: %2 waypoints over %3 s")
                                      .arg(QString::fromStdString(added))
                                      .arg(walk.waypoints.size())
                                      .arg(static_cast<double>(walk.waypoints.back().timeMs) / 1000.0)
                                : error);
}

void WalkTool::updatePreview() {
    if (!view()) return;
    if (m_points.empty()) {
        view()->setPreview({});
        return;
    }
    QPolygonF line = toScene(m_points);
    line << toScene(m_mouse);
    QPainterPath path;
    path.addPolygon(line);
    view()->setPreview(path);
}

}  // namespace libfloor::editor
