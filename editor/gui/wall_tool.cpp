// SPDX-License-Identifier: GPL-3.0-or-later
#include "gui/wall_tool.hpp"

#include "core/document_edits.hpp"
#include "gui/floor_scene.hpp"
#include "gui/floor_view.hpp"
#include "gui/scene_coordinates.hpp"

#include <QKeyEvent>

#include <cmath>
#include <numbers>

namespace libfloor::editor {

void WallTool::deactivate() {
    m_points.clear();
    m_typed.clear();
    Tool::deactivate();
}

std::optional<Vec2> WallTool::anchor() const {
    if (m_points.empty()) return std::nullopt;
    return m_points.back();
}

void WallTool::mousePressed(const ToolEvent& event) {
    if (event.button == Qt::RightButton) {
        finish();
        return;
    }
    if (event.button == Qt::LeftButton) addPoint(event.snapped);
}

void WallTool::mouseMoved(const ToolEvent& event) {
    m_mouse = event.snapped;
    updatePreview();
}

void WallTool::mouseDoubleClicked(const ToolEvent&) { finish(); }

bool WallTool::keyPressed(QKeyEvent* event) {
    const QString text = event->text();
    if (!text.isEmpty() && (text[0].isDigit() || text == ".")) {
        m_typed += text;
        updatePreview();
        return true;
    }
    switch (event->key()) {
    case Qt::Key_Backspace:
        if (!m_typed.isEmpty()) m_typed.chop(1);
        updatePreview();
        return true;
    case Qt::Key_Return:
    case Qt::Key_Enter: {
        bool ok = false;
        const double typed = m_typed.toDouble(&ok);
        m_typed.clear();
        if (!ok || m_points.empty() || typed <= 0.0) {
            finish();
            return true;
        }
        Vec2 direction = m_mouse - m_points.back();
        if (length(direction) < 1e-9) direction = {1, 0};
        addPoint(m_points.back() + direction * (typed / length(direction)));
        return true;
    }
    case Qt::Key_Escape: finish(); return true;
    default: return false;
    }
}

void WallTool::addPoint(Vec2 point) {
    if (!m_points.empty()) {
        const Vec2 from = m_points.back();
        if (distance(from, point) < 1e-6) return;
        Wall wall;
        wall.start = from;
        wall.end = point;
        wall.thickness = m_defaults.wallThickness;
        wall.material = m_defaults.wallMaterial;
        wall.kind = m_defaults.wallKind;
        FloorScene* scene = view()->floorScene();
        const QString error = addElement(scene->document(), wall, scene->floorId());
        if (!error.isEmpty()) {
            emit status(error);
            return;
        }
        if (m_points.size() >= 2 && distance(point, m_points.front()) < 1e-6) {  // closed the chain
            finish();
            return;
        }
    }
    m_points.push_back(point);
    updatePreview();
}

void WallTool::finish() {
    m_points.clear();
    m_typed.clear();
    if (view()) view()->setPreview({});
    emit status(QStringLiteral("Wall: click to start a chain of walls"));
}

void WallTool::updatePreview() {
    if (!view() || m_points.empty()) return;
    QPainterPath path;
    path.moveTo(toScene(m_points.front()));
    for (std::size_t i = 1; i < m_points.size(); ++i) path.lineTo(toScene(m_points[i]));
    path.lineTo(toScene(m_mouse));
    view()->setPreview(path);
    const Vec2 d = m_mouse - m_points.back();
    const double angle = std::atan2(d.y, d.x) * 180.0 / std::numbers::pi;
    emit status(QStringLiteral("Wall: length %1 m, angle %2°%3")
                    .arg(length(d), 0, 'f', 2)
                    .arg(angle, 0, 'f', 1)
                    .arg(m_typed.isEmpty() ? QString() : QStringLiteral(" — typed length %1 m (Enter)").arg(m_typed)));
}

}  // namespace libfloor::editor
