// SPDX-License-Identifier: GPL-3.0-or-later
#include "gui/building_view_3d.hpp"

#include "gui/camera_framing.hpp"

#include <libfloor/export/display_palette.hpp>
#include <libfloor/geometry/building_mesh.hpp>

#include <QMouseEvent>
#include <QVector2D>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

namespace libfloor::editor {
namespace {

// Plain Lambert shading with a head light and some ambient; flat normals per triangle.
constexpr const char* kVertexShader = R"(
attribute vec3 position;
attribute vec3 normal;
attribute vec4 colour;
uniform mat4 mvp;
varying vec4 shade;
varying float z;
void main() {
    z = position.z;
    vec3 light = normalize(vec3(0.4, 0.3, 0.85));
    float lambert = 0.45 + 0.55 * abs(dot(normalize(normal), light));
    shade = vec4(colour.rgb * lambert, colour.a);
    gl_Position = mvp * vec4(position, 1.0);
}
)";
constexpr const char* kFragmentShader = R"(
// A part cut to one storey (an elevator shaft with a floor isolated) drops what lies outside it.
uniform vec2 zRange;
varying vec4 shade;
varying float z;
void main() {
    if (z < zRange.x || z > zRange.y) discard;
    gl_FragColor = shade;
}
)";

constexpr float kFovY = 40.0f;
constexpr float kUncut = 1e9f;

}  // namespace

void BuildingView3D::Bounds::add(const QVector3D& p) {
    low = QVector3D(std::min(low.x(), p.x()), std::min(low.y(), p.y()), std::min(low.z(), p.z()));
    high = QVector3D(std::max(high.x(), p.x()), std::max(high.y(), p.y()), std::max(high.z(), p.z()));
}

BuildingView3D::BuildingView3D(QWidget* parent) : QOpenGLWidget(parent) { setMinimumSize(200, 150); }

BuildingView3D::~BuildingView3D() {
    makeCurrent();
    m_buffer.destroy();
    doneCurrent();
}

void BuildingView3D::setBuilding(const Building& building) {
    const BuildingMesh mesh = buildBuildingMesh(building);
    m_vertices.clear();
    m_ranges.clear();
    m_buildingBounds = {};
    m_floorBounds.clear();
    m_storeys.clear();
    for (const Floor& floor : building.floors)
        m_storeys[floor.id] = {static_cast<float>(floor.elevation - floor.slabThickness), static_cast<float>(floor.elevation + floor.height)};
    for (const MeshPart& part : mesh.parts) {
        const DisplayMaterial look = displayMaterial(part.meshClass, part.material);
        const auto channel = [](int value) { return static_cast<float>(value) / 255.0f; };
        const float r = channel(look.colour.red), g = channel(look.colour.green), b = channel(look.colour.blue);
        const float a = static_cast<float>(std::max(look.opacity, 0.35));
        Range range{part.floorId, static_cast<int>(m_vertices.size() / 10), 0, look.opacity < 1.0, part.meshClass == MeshClass::Slab, {}};
        if (part.meshClass == MeshClass::Elevator)
            for (const Elevator& elevator : building.elevators)
                if (elevator.id == part.elementId) range.servedFloors = elevator.floors;
        if (part.meshClass == MeshClass::Stair || part.meshClass == MeshClass::Escalator)
            for (const Stair& stair : building.stairs)
                if (stair.id == part.elementId && stair.upperFloor != part.floorId) range.upperFloor = stair.upperFloor;
        Bounds& floorBounds = m_floorBounds[part.floorId];
        for (const auto& triangle : part.triangles) {
            if (triangle[0] >= part.vertices.size() || triangle[1] >= part.vertices.size() || triangle[2] >= part.vertices.size()) continue;
            const Vec3 p0 = part.vertices[triangle[0]], p1 = part.vertices[triangle[1]], p2 = part.vertices[triangle[2]];
            const Vec3 n = cross(p1 - p0, p2 - p0);
            for (const Vec3& p : {p0, p1, p2}) {
                m_vertices.insert(m_vertices.end(), {static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z),
                                                     static_cast<float>(n.x), static_cast<float>(n.y), static_cast<float>(n.z), r, g, b, a});
                const QVector3D q(static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z));
                m_buildingBounds.add(q);
                if (range.servedFloors.empty()) floorBounds.add(q);
                if (!range.upperFloor.empty()) m_floorBounds[range.upperFloor].add(q);
                // A shaft counts for each floor it serves, as far as it is drawn with that floor.
                for (const std::string& served : range.servedFloors)
                    if (const auto storey = m_storeys.find(served); storey != m_storeys.end())
                        m_floorBounds[served].add(QVector3D(q.x(), q.y(), std::clamp(q.z(), storey->second.low, storey->second.high)));
            }
            range.count += 3;
        }
        if (range.count > 0) m_ranges.push_back(range);
    }
    if (!m_vertices.empty()) {
        updateShownSphere();
        if (!m_framed) resetCamera();
    }
    m_dirty = true;
    update();
}

void BuildingView3D::updateShownSphere() {
    const auto floor = m_floorBounds.find(m_isolated);
    const Bounds& shown = !m_isolated.empty() && floor != m_floorBounds.end() ? floor->second : m_buildingBounds;
    if (shown.empty()) return;
    m_sphereCentre = (shown.low + shown.high) / 2.0f;
    m_radius = std::max(1.0f, (shown.high - shown.low).length() / 2.0f);
}

float BuildingView3D::aspect() const { return static_cast<float>(width()) / static_cast<float>(std::max(1, height())); }

QVector3D BuildingView3D::towardsEye() const {
    const float yaw = qDegreesToRadians(m_yaw), pitch = qDegreesToRadians(m_pitch);
    return {std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw), std::sin(pitch)};
}

void BuildingView3D::frameShownPart() {
    std::vector<QVector3D> points;
    for (const Range& range : m_ranges) {
        if (!shown(range)) continue;
        const Storey* storey = cutTo(range);
        for (int v = range.first; v < range.first + range.count; ++v) {
            const float* p = m_vertices.data() + static_cast<std::size_t>(v) * 10;
            points.emplace_back(p[0], p[1], storey ? std::clamp(p[2], storey->low, storey->high) : p[2]);
        }
    }
    if (points.empty()) return;
    const CameraFrame frame = frameView(points, towardsEye(), QVector3D(0, 0, 1), kFovY, aspect());
    m_centre = frame.target;
    m_distance = frame.distance;
}

bool BuildingView3D::shown(const Range& range) const {
    return m_isolated.empty() || range.floorId == m_isolated || range.upperFloor == m_isolated ||
           std::find(range.servedFloors.begin(), range.servedFloors.end(), m_isolated) != range.servedFloors.end();
}

const BuildingView3D::Storey* BuildingView3D::cutTo(const Range& range) const {
    if (m_isolated.empty() || range.servedFloors.empty()) return nullptr;
    const auto storey = m_storeys.find(m_isolated);
    return storey == m_storeys.end() ? nullptr : &storey->second;
}

void BuildingView3D::setIsolatedFloor(const std::string& floorId) {
    if (floorId != m_isolated) {
        m_isolated = floorId;
        updateShownSphere();
        frameShownPart();
    }
    update();
}

void BuildingView3D::resetCamera() {
    m_yaw = -35.0f;
    m_pitch = 35.0f;
    frameShownPart();
    m_framed = !m_vertices.empty();
    update();
}

void BuildingView3D::initializeGL() {
    initializeOpenGLFunctions();
    m_program.addShaderFromSourceCode(QOpenGLShader::Vertex, kVertexShader);
    m_program.addShaderFromSourceCode(QOpenGLShader::Fragment, kFragmentShader);
    m_program.bindAttributeLocation("position", 0);
    m_program.bindAttributeLocation("normal", 1);
    m_program.bindAttributeLocation("colour", 2);
    m_program.link();
    m_buffer.create();
    m_dirty = true;
    resetCamera();
}

void BuildingView3D::upload() {
    m_buffer.bind();
    m_buffer.allocate(m_vertices.data(), static_cast<int>(m_vertices.size() * sizeof(float)));
    m_buffer.release();
    m_dirty = false;
}

void BuildingView3D::resizeGL(int, int) {}

void BuildingView3D::paintGL() {
    glClearColor(0.93f, 0.94f, 0.96f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (m_vertices.empty() || !m_program.isLinked()) return;
    if (m_dirty) upload();
    glEnable(GL_DEPTH_TEST);
    // Every part is closed with outward normals: hiding back faces keeps coincident faces of
    // opposite orientation (a wall's foot on the slab, a door leaf's edge on its jamb) from fighting.
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    QMatrix4x4 projection;
    const QVector3D eye = m_centre + m_distance * towardsEye();
    const DepthRange depth = depthRange((eye - m_sphereCentre).length(), m_radius);
    projection.perspective(kFovY, aspect(), depth.nearPlane, depth.farPlane);
    QMatrix4x4 view;
    view.lookAt(eye, m_centre, QVector3D(0, 0, 1));  // z up, as the building frame
    m_program.bind();
    m_program.setUniformValue("mvp", projection * view);
    m_buffer.bind();
    m_program.enableAttributeArray(0);
    m_program.enableAttributeArray(1);
    m_program.enableAttributeArray(2);
    m_program.setAttributeBuffer(0, GL_FLOAT, 0, 3, 10 * sizeof(float));
    m_program.setAttributeBuffer(1, GL_FLOAT, 3 * sizeof(float), 3, 10 * sizeof(float));
    m_program.setAttributeBuffer(2, GL_FLOAT, 6 * sizeof(float), 4, 10 * sizeof(float));
    // Opaque parts first, then glass with blending and without depth writes.
    for (bool transparent : {false, true}) {
        if (transparent) {
            glEnable(GL_BLEND);
            glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
            glDepthMask(GL_FALSE);
        }
        for (const Range& range : m_ranges) {
            if (range.transparent != transparent || !shown(range)) continue;
            const Storey* storey = cutTo(range);
            m_program.setUniformValue("zRange", storey ? QVector2D(storey->low, storey->high) : QVector2D(-kUncut, kUncut));
            // The walls of a floor reach up to the top of the slab above: their tops lie in the
            // slab's top face. The slab is pulled towards the eye by a depth step so that it wins.
            if (range.slab) {
                glEnable(GL_POLYGON_OFFSET_FILL);
                glPolygonOffset(-1.0f, -2.0f);
            }
            glDrawArrays(GL_TRIANGLES, range.first, range.count);
            if (range.slab) glDisable(GL_POLYGON_OFFSET_FILL);
        }
    }
    glDepthMask(GL_TRUE);
    glDisable(GL_CULL_FACE);
    glDisable(GL_BLEND);
    m_buffer.release();
    m_program.release();
}

void BuildingView3D::mousePressEvent(QMouseEvent* event) { m_lastMouse = event->position().toPoint(); }

void BuildingView3D::mouseMoveEvent(QMouseEvent* event) {
    const QPoint delta = event->position().toPoint() - m_lastMouse;
    m_lastMouse = event->position().toPoint();
    if (!(event->buttons() & Qt::LeftButton)) return;
    m_yaw -= static_cast<float>(delta.x()) * 0.4f;
    m_pitch = std::clamp(m_pitch + static_cast<float>(delta.y()) * 0.4f, -5.0f, 89.0f);
    update();
}

void BuildingView3D::wheelEvent(QWheelEvent* event) {
    m_distance = std::clamp(m_distance * std::pow(0.85f, static_cast<float>(event->angleDelta().y()) / 120.0f), m_radius * 0.2f, m_radius * 10.0f);
    update();
}

}  // namespace libfloor::editor
