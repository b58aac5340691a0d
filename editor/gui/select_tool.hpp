// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "gui/tool.hpp"

#include <QPointF>

#include <string>
#include <vector>

namespace libfloor::editor {

// Click selects (Shift adds or removes), a drag on empty ground or on an unselected room or
// floor area selects everything inside the box, a drag on a selected element moves the selection (snapped; Ctrl for free), Alt + drag
// rotates it in 15° steps about its centre. With one wall, polygon, room or elevator selected,
// dragging one of its corners moves just that corner. Each drag is one undo step. Delete removes the
// selection, arrow keys nudge it by the grid step.
class SelectTool : public Tool {
    Q_OBJECT
public:
    explicit SelectTool(QObject* parent = nullptr) : Tool(QStringLiteral("Select"), parent) {}

    void mousePressed(const ToolEvent& event) override;
    void mouseMoved(const ToolEvent& event) override;
    void mouseReleased(const ToolEvent& event) override;
    bool keyPressed(QKeyEvent* event) override;
    bool showsSnapMarker() const override { return m_mode == Mode::Move || m_mode == Mode::Vertex; }

private:
    enum class Mode { Idle, Box, Move, Rotate, Vertex };
    Mode m_mode = Mode::Idle;
    Vec2 m_pressRaw;
    Vec2 m_last;           // snapped point the last move step went to
    double m_lastAngle = 0.0;
    Vec2 m_centre;
    bool m_moved = false;
    std::vector<std::string> m_pressSelection;
    std::string m_pressedArea;
    std::size_t m_vertex = 0;   // Vertex mode: which corner of the selected element  // an unselected room or floor polygon: selected if no box is dragged
};

}  // namespace libfloor::editor
