// SPDX-License-Identifier: GPL-3.0-or-later
#include "gui/calibrate_tool.hpp"

#include "core/document.hpp"
#include "core/document_edits.hpp"
#include "gui/floor_scene.hpp"
#include "gui/floor_view.hpp"
#include "gui/scene_coordinates.hpp"

#include <QInputDialog>

namespace libfloor::editor {

void CalibrateTool::activate(FloorView* view) {
    Tool::activate(view);
    m_first.reset();
    emit status(QStringLiteral("Calibrate: click the first of two points with a known distance"));
}

void CalibrateTool::deactivate() {
    m_first.reset();
    Tool::deactivate();
}

void CalibrateTool::mouseMoved(const ToolEvent& event) {
    if (!m_first) return;
    QPainterPath path;
    path.moveTo(toScene(*m_first));
    path.lineTo(toScene(event.raw));
    view()->setPreview(path);
    emit status(QStringLiteral("Calibrate: %1 m on the plan as it lies now").arg(distance(*m_first, event.raw), 0, 'f', 3));
}

void CalibrateTool::mousePressed(const ToolEvent& event) {
    if (event.button != Qt::LeftButton) return;
    if (!m_first) {
        m_first = event.raw;
        return;
    }
    const Vec2 first = *m_first;
    m_first.reset();
    view()->setPreview({});
    FloorScene* scene = view()->floorScene();
    bool ok = false;
    const double measured = distance(first, event.raw);
    const double metres = QInputDialog::getDouble(view(), QStringLiteral("Calibrate background"),
                                                  QStringLiteral("True distance between the two points (m):"), measured,
                                                  0.001, 1e6, 3, &ok);
    if (!ok) return;
    const QString error = calibrateFloorBackground(scene->document(), scene->floorId(), first, event.raw, metres);
    emit status(error.isEmpty() ? QStringLiteral("Background scaled by %1").arg(metres / measured) : error);
}

}  // namespace libfloor::editor
