// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "gui/draw_defaults.hpp"
#include "gui/tool.hpp"

#include <string>

namespace libfloor::editor {

// Drops a door or a window onto the wall under the mouse, centred where it is clicked and
// kept inside the wall.
class OpeningTool : public Tool {
    Q_OBJECT
public:
    OpeningTool(bool door, const DrawDefaults& defaults, QObject* parent = nullptr);

    void mousePressed(const ToolEvent& event) override;
    void mouseMoved(const ToolEvent& event) override;
    bool wantsSnapping() const override { return false; }

private:
    struct Placement {
        std::string wallId;
        double offset = 0.0;
        Vec2 a, b;  // the opening's ends on the wall's centre line
    };
    std::optional<Placement> placementAt(Vec2 point) const;
    double width() const { return m_door ? m_defaults.doorWidth : m_defaults.windowWidth; }

    bool m_door;
    const DrawDefaults& m_defaults;
};

}  // namespace libfloor::editor
