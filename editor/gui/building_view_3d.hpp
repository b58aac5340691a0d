// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The building in 3D, from libfloor's buildBuildingMesh (what the glTF export writes): drag to
// orbit, wheel to zoom, and one floor shown alone or all of them.

#include <libfloor/model/building.hpp>

#include <QMatrix4x4>
#include <QOpenGLBuffer>
#include <QOpenGLFunctions>
#include <QOpenGLShaderProgram>
#include <QOpenGLWidget>
#include <QVector3D>

#include <string>
#include <vector>

namespace libfloor::editor {

class BuildingView3D : public QOpenGLWidget, protected QOpenGLFunctions {
    Q_OBJECT
public:
    explicit BuildingView3D(QWidget* parent = nullptr);
    ~BuildingView3D() override;

    void setBuilding(const Building& building);
    // "" shows every floor.
    void setIsolatedFloor(const std::string& floorId);
    void resetCamera();
    // The next setBuilding places the camera to show the whole building (a new document).
    void frameNextBuilding() { m_framed = false; }

protected:
    void initializeGL() override;
    void resizeGL(int width, int height) override;
    void paintGL() override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;

private:
    struct Range {
        std::string floorId;
        int first = 0;  // vertex range of one mesh part
        int count = 0;
        bool transparent = false;
    };
    void upload();

    std::vector<float> m_vertices;  // position, normal, rgba: 10 floats per vertex
    std::vector<Range> m_ranges;
    bool m_dirty = false;
    bool m_framed = false;  // the camera distance suits the building's size
    std::string m_isolated;
    QVector3D m_centre;
    float m_radius = 10.0f;
    float m_yaw = -35.0f;
    float m_pitch = 35.0f;
    float m_distance = 30.0f;
    QPoint m_lastMouse;
    QOpenGLShaderProgram m_program;
    QOpenGLBuffer m_buffer{QOpenGLBuffer::VertexBuffer};
};

}  // namespace libfloor::editor
