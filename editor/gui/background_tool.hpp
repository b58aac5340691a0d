// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "gui/tool.hpp"

namespace libfloor::editor {

// Drags the current floor's background; Alt + drag turns it about its centre in 15° steps
// (Ctrl: freely). Each drag is one undo step; a locked background is refused with a message.
class BackgroundTool : public Tool {
    Q_OBJECT
public:
    explicit BackgroundTool(QObject* parent = nullptr) : Tool(QStringLiteral("Move background"), parent) {}

    void mousePressed(const ToolEvent& event) override;
    void mouseMoved(const ToolEvent& event) override;
    void mouseReleased(const ToolEvent& event) override;
    bool wantsSnapping() const override { return false; }

private:
    enum class Mode { Idle, Move, Rotate };
    Mode m_mode = Mode::Idle;
    Vec2 m_press;
    Vec2 m_last;
    Vec2 m_centre;
    double m_lastAngle = 0.0;
    bool m_moved = false;
};

}  // namespace libfloor::editor
