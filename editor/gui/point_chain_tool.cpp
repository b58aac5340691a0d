// SPDX-License-Identifier: GPL-3.0-or-later
#include "gui/point_chain_tool.hpp"

#include "gui/floor_view.hpp"

#include <QKeyEvent>

namespace libfloor::editor {

void PointChainTool::deactivate() {
    m_points.clear();
    Tool::deactivate();
}

std::optional<Vec2> PointChainTool::anchor() const {
    if (m_points.empty()) return std::nullopt;
    return m_points.back();
}

void PointChainTool::mousePressed(const ToolEvent& event) {
    if (event.button == Qt::RightButton) {
        finish();
        return;
    }
    if (event.button != Qt::LeftButton) return;
    if (finishesAt(event.snapped)) {
        finish();
        return;
    }
    if (!m_points.empty() && distance(event.snapped, m_points.back()) < 1e-6) return;
    m_points.push_back(event.snapped);
    updatePreview();
}

void PointChainTool::mouseMoved(const ToolEvent& event) {
    m_mouse = event.snapped;
    updatePreview();
}

void PointChainTool::mouseDoubleClicked(const ToolEvent&) { finish(); }

bool PointChainTool::keyPressed(QKeyEvent* event) {
    switch (event->key()) {
    case Qt::Key_Return:
    case Qt::Key_Enter: finish(); return true;
    case Qt::Key_Backspace:
        if (!m_points.empty()) m_points.pop_back();
        if (m_points.empty() && view()) view()->setPreview({});
        updatePreview();
        return true;
    case Qt::Key_Escape: dropChain(); return true;
    default: return false;
    }
}

void PointChainTool::dropChain() {
    m_points.clear();
    if (view()) view()->setPreview({});
}

}  // namespace libfloor::editor
