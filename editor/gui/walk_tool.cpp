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
    : PointChainTool(QStringLiteral("walk"), parent), m_defaults(defaults) {}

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
    dropChain();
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
