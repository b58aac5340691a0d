// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "gui/draw_defaults.hpp"
#include "gui/point_chain_tool.hpp"

#include <libfloor/model/building.hpp>

#include <vector>

namespace libfloor::editor {

// Draws a reference walk on the current floor, waypoint by waypoint. The times are spread by
// distance at walking speed (the first waypoint at 0 ms); edit them in the property panel to
// match a survey log. Enter, double-click or right-click finishes (two waypoints at least),
// Backspace takes the last waypoint back, Escape drops the walk.
class WalkTool : public PointChainTool {
    Q_OBJECT
public:
    static constexpr double kWalkingSpeed = 1.2;  // m/s

    explicit WalkTool(const DrawDefaults& defaults, QObject* parent = nullptr);


private:
    void finish() override;
    void updatePreview() override;

    const DrawDefaults& m_defaults;
};

// Waypoints through `points` with times by distance at `speed` m/s, strictly ascending.
std::vector<Waypoint> timedWaypoints(const std::vector<Vec2>& points, double speed);

}  // namespace libfloor::editor
