// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "gui/draw_defaults.hpp"
#include "gui/point_chain_tool.hpp"

#include <vector>

namespace libfloor::editor {

// Draws a stair (escalator, ramp) as a chain of quads along its centre line, from this floor
// up to the next floor above: each click adds a point; Enter, double-click or right-click
// finishes, Backspace takes the last point back, Escape drops it. The
// rise is spread over the chain by length (edit the quads' heights for landings afterwards).
class StairTool : public PointChainTool {
    Q_OBJECT
public:
    explicit StairTool(const DrawDefaults& defaults, QObject* parent = nullptr)
        : PointChainTool(QStringLiteral("Stair"), parent), m_defaults(defaults) {}


private:
    void finish() override;
    void updatePreview() override;

    const DrawDefaults& m_defaults;
};

}  // namespace libfloor::editor
