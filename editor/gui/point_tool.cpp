// SPDX-License-Identifier: GPL-3.0-or-later
#include "gui/point_tool.hpp"

#include "core/document_edits.hpp"
#include "gui/floor_scene.hpp"
#include "gui/floor_view.hpp"

namespace libfloor::editor {

PointTool::PointTool(ElementKind kind, const DrawDefaults& defaults, QObject* parent)
    : Tool(QString::fromLatin1(toString(kind).data(), static_cast<qsizetype>(toString(kind).size())), parent),
      m_kind(kind), m_defaults(defaults) {}

void PointTool::mousePressed(const ToolEvent& event) {
    if (event.button != Qt::LeftButton) return;
    FloorScene* scene = view()->floorScene();
    const std::string& floor = scene->floorId();
    const Vec2 p = event.snapped;
    ElementValue value = defaultElement(m_kind);
    std::string parent;
    switch (m_kind) {
    case ElementKind::Poi: {
        PointOfInterest poi;
        poi.position = p;
        value = poi;
        parent = floor;
        break;
    }
    case ElementKind::AccessPoint: {
        AccessPoint ap;
        ap.floor = floor;
        ap.position = Vec3{p.x, p.y, m_defaults.accessPointHeight};
        value = ap;
        break;
    }
    case ElementKind::Beacon: {
        Beacon beacon;
        beacon.floor = floor;
        beacon.position = {p.x, p.y, m_defaults.beaconHeight};
        value = beacon;
        break;
    }
    case ElementKind::Reference: {
        ReferenceMeasurement reference;
        reference.floor = floor;
        reference.position = {p.x, p.y, m_defaults.phoneHeight};
        value = reference;
        break;
    }
    case ElementKind::GroundTruth: {
        GroundTruthPoint point;
        point.floor = floor;
        point.position = {p.x, p.y, m_defaults.phoneHeight};
        value = point;
        break;
    }
    default: return;
    }
    std::string added;
    const QString error = addElement(scene->document(), value, parent, &added);
    if (error.isEmpty()) scene->setSelectedIds({added});
    emit status(error.isEmpty() ? QStringLiteral("%1 placed at %2, %3").arg(name()).arg(p.x).arg(p.y) : error);
}

}  // namespace libfloor::editor
