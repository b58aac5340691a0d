// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "gui/draw_defaults.hpp"
#include "gui/tool.hpp"

#include <vector>

namespace libfloor::editor {

// Draws a stair (escalator, ramp) as a chain of quads along its centre line, from this floor
// up to the next floor above: each click adds a point; Enter or double-click finishes. The
// rise is spread over the chain by length (edit the quads' heights for landings afterwards).
class StairTool : public Tool {
    Q_OBJECT
public:
    explicit StairTool(const DrawDefaults& defaults, QObject* parent = nullptr)
        : Tool(QStringLiteral("Stair"), parent), m_defaults(defaults) {}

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

}  // namespace libfloor::editor
