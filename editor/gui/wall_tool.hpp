// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "gui/draw_defaults.hpp"
#include "gui/tool.hpp"

#include <QString>

#include <vector>

namespace libfloor::editor {

// Draws a chain of walls: each click adds a wall from the previous point. Typing a number and
// Enter places the next point at that distance towards the mouse. Double-click, right-click,
// Enter without a number or Escape ends the chain; clicking its first point closes it.
class WallTool : public Tool {
    Q_OBJECT
public:
    explicit WallTool(const DrawDefaults& defaults, QObject* parent = nullptr)
        : Tool(QStringLiteral("Wall"), parent), m_defaults(defaults) {}

    void deactivate() override;
    void mousePressed(const ToolEvent& event) override;
    void mouseMoved(const ToolEvent& event) override;
    void mouseDoubleClicked(const ToolEvent& event) override;
    bool keyPressed(QKeyEvent* event) override;
    std::optional<Vec2> anchor() const override;

private:
    void addPoint(Vec2 point);
    void finish();
    void updatePreview();

    const DrawDefaults& m_defaults;
    std::vector<Vec2> m_points;
    Vec2 m_mouse;
    QString m_typed;
};

}  // namespace libfloor::editor
