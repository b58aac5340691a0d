// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "gui/tool.hpp"

#include <libfloor_rt/routing/router.hpp>

#include <functional>
#include <memory>
#include <optional>

namespace libfloor::editor {

struct BuiltMap;

// Shows the runtime's route between two clicked points (also across floors: click the start,
// switch floor, click the destination) on the last built map.
class RouteTool : public Tool {
    Q_OBJECT
public:
    using MapSource = std::function<std::shared_ptr<const BuiltMap>()>;
    explicit RouteTool(MapSource map, QObject* parent = nullptr);

    void activate(FloorView* view) override;
    void mousePressed(const ToolEvent& event) override;
    bool wantsSnapping() const override { return false; }

signals:
    void routeFound(const libfloor::rt::RouteResult& route, std::shared_ptr<const libfloor::editor::BuiltMap> map);

private:
    MapSource m_map;
    std::optional<rt::RouteEndpoint> m_start;
};

}  // namespace libfloor::editor
