// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/element_kind.hpp"
#include "gui/tool.hpp"

#include <libfloor/model/building.hpp>

#include <vector>

namespace libfloor::editor {

// Draws a polygon element point by point: floor polygons (adding or removing area), rooms and
// elevator shafts. Double-click, Enter or a click on the first point closes it; Backspace takes
// the last point back; Escape drops it.
class PolygonTool : public Tool {
    Q_OBJECT
public:
    enum class Target { FloorArea, FloorCutout, Room, Elevator };
    PolygonTool(Target target, QObject* parent = nullptr);

    void deactivate() override;
    void mousePressed(const ToolEvent& event) override;
    void mouseMoved(const ToolEvent& event) override;
    void mouseDoubleClicked(const ToolEvent& event) override;
    bool keyPressed(QKeyEvent* event) override;
    std::optional<Vec2> anchor() const override;

private:
    void close();
    void updatePreview();

    Target m_target;
    std::vector<Vec2> m_points;
    Vec2 m_mouse;
};

}  // namespace libfloor::editor
