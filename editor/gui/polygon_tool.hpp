// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/element_kind.hpp"
#include "gui/point_chain_tool.hpp"

#include <libfloor/model/building.hpp>

#include <vector>

namespace libfloor::editor {

// Draws a polygon element point by point: floor polygons (adding or removing area), rooms and
// elevator shafts. Double-click, Enter or a click on the first point closes it; Backspace takes
// the last point back; Escape drops it.
class PolygonTool : public PointChainTool {
    Q_OBJECT
public:
    enum class Target { FloorArea, FloorCutout, Room, Elevator };
    PolygonTool(Target target, QObject* parent = nullptr);


private:
    void finish() override;
    void updatePreview() override;
    bool finishesAt(Vec2 point) const override;

    Target m_target;
};

}  // namespace libfloor::editor
