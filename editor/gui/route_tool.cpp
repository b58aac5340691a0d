// SPDX-License-Identifier: GPL-3.0-or-later
#include "gui/route_tool.hpp"

#include "gui/built_map.hpp"
#include "gui/floor_scene.hpp"
#include "gui/floor_view.hpp"

namespace libfloor::editor {

RouteTool::RouteTool(MapSource map, QObject* parent) : Tool(QStringLiteral("Route"), parent), m_map(std::move(map)) {}

void RouteTool::activate(FloorView* view) {
    Tool::activate(view);
    emit status(m_map() ? QStringLiteral("Route: click the start") : QStringLiteral("Route: build the map first (Build ▸ Build map)"));
}

void RouteTool::mousePressed(const ToolEvent& event) {
    if (event.button != Qt::LeftButton) return;
    const std::shared_ptr<const BuiltMap> map = m_map();
    if (!map || !map->ok) {
        emit status(QStringLiteral("Route: build the map first (Build ▸ Build map)"));
        return;
    }
    const int floor = map->bundle.floorIndex(view()->floorScene()->floorId());
    if (floor < 0) {
        emit status(QStringLiteral("Route: this floor was added after the last build; build again"));
        return;
    }
    const rt::RouteEndpoint point{event.raw.x, event.raw.y, floor, std::nullopt};
    if (!m_start) {
        m_start = point;
        emit status(QStringLiteral("Route: click the destination (on any floor)"));
        return;
    }
    rt::RouteQuery query;
    query.from = *m_start;
    query.to = point;
    m_start.reset();
    const rt::Router router = rt::Router::fromBundle(map->bundle);
    const rt::RouteResult route = router.route(query);
    if (route.ok())
        emit status(QStringLiteral("Route: %1 m, %2 s").arg(route.length, 0, 'f', 1).arg(route.time, 0, 'f', 0));
    else
        emit status(QStringLiteral("No route: %1").arg(QString::fromStdString(route.message)));
    emit routeFound(route, map);
}

}  // namespace libfloor::editor
