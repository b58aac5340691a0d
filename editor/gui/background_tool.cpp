// SPDX-License-Identifier: GPL-3.0-or-later
#include "gui/background_tool.hpp"

#include "core/background_calibration.hpp"
#include "core/document.hpp"
#include "core/document_edits.hpp"
#include "gui/floor_scene.hpp"
#include "gui/floor_view.hpp"

#include <cmath>
#include <numbers>

namespace libfloor::editor {

void BackgroundTool::mousePressed(const ToolEvent& event) {
    m_mode = Mode::Idle;
    if (event.button != Qt::LeftButton) return;
    FloorScene* scene = view()->floorScene();
    const std::string& floorId = scene->floorId();
    // Refused at the press, so a locked background never starts a drag.
    const Floor* floor = findFloor(scene->document().building(), floorId);
    if (!floor || !floor->background) {
        emit status(QStringLiteral("Floor '%1' has no background to move.").arg(QString::fromStdString(floorId)));
        return;
    }
    if (floor->background->locked) {
        emit status(QStringLiteral("The background of floor '%1' is locked; unlock it (background.locked) to move it.")
                        .arg(QString::fromStdString(floorId)));
        return;
    }
    m_press = m_last = event.raw;
    m_moved = false;
    m_lastAngle = 0.0;
    m_centre = backgroundPoint(*floor->background, 0.5, 0.5);
    m_mode = (event.modifiers & Qt::AltModifier) ? Mode::Rotate : Mode::Move;
}

void BackgroundTool::mouseMoved(const ToolEvent& event) {
    if (m_mode == Mode::Idle) return;
    FloorScene* scene = view()->floorScene();
    QString error;
    if (m_mode == Mode::Move) {
        const Vec2 delta = event.raw - m_last;
        if (length(delta) < 1e-9) return;
        error = moveFloorBackground(scene->document(), scene->floorId(), delta, m_moved);
        m_last = event.raw;
    } else {
        const Vec2 a = m_press - m_centre, b = event.raw - m_centre;
        double angle = std::atan2(cross(a, b), dot(a, b)) * 180.0 / std::numbers::pi;
        if (!(event.modifiers & Qt::ControlModifier)) angle = std::round(angle / 15.0) * 15.0;
        const double step = angle - m_lastAngle;
        if (std::abs(step) < 1e-9) return;
        error = rotateFloorBackground(scene->document(), scene->floorId(), step, m_centre, m_moved);
        m_lastAngle = angle;
    }
    if (!error.isEmpty()) {
        emit status(error);
        m_mode = Mode::Idle;
        return;
    }
    m_moved = true;
}

void BackgroundTool::mouseReleased(const ToolEvent&) { m_mode = Mode::Idle; }

}  // namespace libfloor::editor
