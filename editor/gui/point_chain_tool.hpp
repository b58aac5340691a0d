// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "gui/tool.hpp"

#include <vector>

namespace libfloor::editor {

// The input every point-by-point tool shares (polygons, stairs, walks): a left click adds a
// point, a right click, double-click or Enter finishes, Backspace takes the last point back,
// Escape drops them all. Subclasses say what finishing makes and how the preview looks.
class PointChainTool : public Tool {
    Q_OBJECT
public:
    using Tool::Tool;

    void deactivate() override;
    void mousePressed(const ToolEvent& event) override;
    void mouseMoved(const ToolEvent& event) override;
    void mouseDoubleClicked(const ToolEvent& event) override;
    bool keyPressed(QKeyEvent* event) override;
    std::optional<Vec2> anchor() const override;

protected:
    virtual void finish() = 0;
    virtual void updatePreview() = 0;
    // Whether a left click at `point` finishes the chain instead of adding to it.
    virtual bool finishesAt(Vec2 /*point*/) const { return false; }
    // Empties the chain and its preview (after finishing, or on Escape).
    void dropChain();

    std::vector<Vec2> m_points;
    Vec2 m_mouse;
};

}  // namespace libfloor::editor
