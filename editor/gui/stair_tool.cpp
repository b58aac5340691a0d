// SPDX-License-Identifier: GPL-3.0-or-later
#include "gui/stair_tool.hpp"

#include "core/document.hpp"
#include "core/document_edits.hpp"
#include "gui/floor_scene.hpp"
#include "gui/floor_view.hpp"
#include "gui/scene_coordinates.hpp"

#include <QKeyEvent>

namespace libfloor::editor {

void StairTool::finish() {
    const std::vector<Vec2> points = std::move(m_points);
    m_points.clear();
    if (view()) view()->setPreview({});
    if (points.size() < 2) return;
    FloorScene* scene = view()->floorScene();
    const Building& building = scene->document().building();
    const Floor* lower = findFloor(building, scene->floorId());
    const Floor* upper = nullptr;
    for (const Floor& floor : building.floors)
        if (lower && floor.elevation > lower->elevation && (!upper || floor.elevation < upper->elevation)) upper = &floor;
    if (!lower || !upper) {
        emit status(QStringLiteral("Stair: there is no floor above this one to lead to"));
        return;
    }
    double total = 0.0;
    for (std::size_t i = 1; i < points.size(); ++i) total += distance(points[i - 1], points[i]);
    const double rise = upper->elevation - lower->elevation;
    Stair stair;
    stair.kind = m_defaults.stairKind;
    stair.lowerFloor = lower->id;
    stair.upperFloor = upper->id;
    stair.access.wheelchair = stair.kind == StairKind::Ramp;
    double run = 0.0;
    for (std::size_t i = 1; i < points.size(); ++i) {
        const double z0 = rise * run / total;
        run += distance(points[i - 1], points[i]);
        const double z1 = i + 1 == points.size() ? rise : rise * run / total;
        stair.quads.push_back({{points[i - 1].x, points[i - 1].y, z0}, {points[i].x, points[i].y, z1}, m_defaults.stairWidth});
    }
    std::string added;
    const QString error = addElement(scene->document(), stair, {}, &added);
    if (error.isEmpty()) scene->setSelectedIds({added});
    emit status(error.isEmpty() ? QStringLiteral("Stair from %1 to %2 added").arg(QString::fromStdString(lower->id), QString::fromStdString(upper->id)) : error);
}

void StairTool::updatePreview() {
    if (!view() || m_points.empty()) return;
    QPainterPath path;
    path.moveTo(toScene(m_points.front()));
    for (std::size_t i = 1; i < m_points.size(); ++i) path.lineTo(toScene(m_points[i]));
    path.lineTo(toScene(m_mouse));
    QPainterPathStroker stroker;
    stroker.setWidth(m_defaults.stairWidth);
    stroker.setCapStyle(Qt::FlatCap);
    view()->setPreview(stroker.createStroke(path));
}

}  // namespace libfloor::editor
