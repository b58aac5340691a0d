// SPDX-License-Identifier: GPL-3.0-or-later
#include "gui/opening_tool.hpp"

#include "core/document.hpp"
#include "core/document_edits.hpp"
#include "gui/floor_scene.hpp"
#include "gui/floor_view.hpp"
#include "gui/scene_coordinates.hpp"

#include <algorithm>

namespace libfloor::editor {

OpeningTool::OpeningTool(bool door, const DrawDefaults& defaults, QObject* parent)
    : Tool(door ? QStringLiteral("Door") : QStringLiteral("Window"), parent), m_door(door), m_defaults(defaults) {}

std::optional<OpeningTool::Placement> OpeningTool::placementAt(Vec2 point) const {
    const FloorScene* scene = view()->floorScene();
    const Floor* floor = findFloor(scene->document().building(), scene->floorId());
    if (!floor) return std::nullopt;
    std::optional<Placement> best;
    double bestDistance = 0.0;
    for (const Wall& wall : floor->walls) {
        const Vec2 along = wall.end - wall.start;
        const double len = length(along);
        if (len < width()) continue;
        const Vec2 u = along * (1.0 / len);
        const double t = std::clamp(dot(point - wall.start, u), 0.0, len);
        const double d = distance(wall.start + u * t, point);
        if (d > wall.thickness / 2.0 + view()->pickTolerance() || (best && d >= bestDistance)) continue;
        const double offset = std::clamp(t - width() / 2.0, 0.0, len - width());
        best = Placement{wall.id, offset, wall.start + u * offset, wall.start + u * (offset + width())};
        bestDistance = d;
    }
    return best;
}

void OpeningTool::mouseMoved(const ToolEvent& event) {
    const auto placement = placementAt(event.raw);
    QPainterPath path;
    if (placement) {
        path.moveTo(toScene(placement->a));
        path.lineTo(toScene(placement->b));
        path.addEllipse(toScene(placement->a), 0.08, 0.08);
        path.addEllipse(toScene(placement->b), 0.08, 0.08);
    }
    view()->setPreview(path);
    emit status(placement ? QStringLiteral("%1 on %2 at %3 m").arg(name(), QString::fromStdString(placement->wallId)).arg(placement->offset, 0, 'f', 2)
                          : QStringLiteral("%1: move onto a wall long enough for it").arg(name()));
}

void OpeningTool::mousePressed(const ToolEvent& event) {
    if (event.button != Qt::LeftButton) return;
    const auto placement = placementAt(event.raw);
    if (!placement) return;
    FloorScene* scene = view()->floorScene();
    std::string added;
    QString error;
    if (m_door) {
        Door door;
        door.offset = placement->offset;
        door.width = width();
        error = addElement(scene->document(), door, placement->wallId, &added);
    } else {
        Window window;
        window.offset = placement->offset;
        window.width = width();
        error = addElement(scene->document(), window, placement->wallId, &added);
    }
    if (error.isEmpty()) scene->setSelectedIds({added});
    else emit status(error);
}

}  // namespace libfloor::editor
