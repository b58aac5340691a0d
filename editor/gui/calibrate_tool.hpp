// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "gui/tool.hpp"

#include <optional>

namespace libfloor::editor {

// Two-point background calibration: click two points on the plan whose distance you know,
// then type it; the background is scaled about the first point.
class CalibrateTool : public Tool {
    Q_OBJECT
public:
    explicit CalibrateTool(QObject* parent = nullptr) : Tool(QStringLiteral("Calibrate background"), parent) {}

    void activate(FloorView* view) override;
    void deactivate() override;
    void mousePressed(const ToolEvent& event) override;
    void mouseMoved(const ToolEvent& event) override;
    bool wantsSnapping() const override { return false; }

private:
    std::optional<Vec2> m_first;
};

}  // namespace libfloor::editor
