// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "gui/draw_defaults.hpp"
#include "gui/tool.hpp"

#include <libfloor/model/building.hpp>

#include <vector>

namespace libfloor::editor {

// Draws a reference walk on the current floor, waypoint by waypoint. The times are spread by
// distance at walking speed (the first waypoint at 0 ms); edit them in the property panel to
// match a survey log. Enter, double-click or right-click finishes (two waypoints at least),
// Backspace takes the last waypoint back, Escape drops the walk.
class WalkTool : public Tool {
    Q_OBJECT
public:
    static constexpr double kWalkingSpeed = 1.2;  // m/s

    explicit WalkTool(const DrawDefaults& defaults, QObject* parent = nullptr);

    void deactivate() override;
    void mousePressed(const ToolEvent& event) override;
    void mouseMoved(const ToolEvent& event) override;
    void mouseDoubleClicked(const ToolEvent& event) override;
    bool keyPressed(QKeyEvent* event) override;
    std::optional<Vec2> anchor() const override;

private:
    void finish();
    void updatePreview();

    const DrawDefaults& m_defaults;
    std::vector<Vec2> m_points;
    Vec2 m_mouse;
};

// Waypoints through `points` with times by distance at `speed` m/s, strictly ascending.
std::vector<Waypoint> timedWaypoints(const std::vector<Vec2>& points, double speed);

}  // namespace libfloor::editor
