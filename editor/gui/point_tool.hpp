// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "core/element_kind.hpp"
#include "gui/draw_defaults.hpp"
#include "gui/tool.hpp"

namespace libfloor::editor {

// Places one point element per click: points of interest, access points, beacons, reference
// measurements, ground-truth points (at the default heights of the drawing toolbar).
class PointTool : public Tool {
    Q_OBJECT
public:
    PointTool(ElementKind kind, const DrawDefaults& defaults, QObject* parent = nullptr);

    void mousePressed(const ToolEvent& event) override;

private:
    ElementKind m_kind;
    const DrawDefaults& m_defaults;
};

}  // namespace libfloor::editor
