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

#include <map>
#include <string>
#include <vector>

namespace libfloor::editor {

class BuildingView3D : public QOpenGLWidget, protected QOpenGLFunctions {
    Q_OBJECT
public:
    explicit BuildingView3D(QWidget* parent = nullptr);
    ~BuildingView3D() override;

    void setBuilding(const Building& building);
    // "" shows every floor. A change of floor frames the floor shown, keeping the view's angles.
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
        bool slab = false;  // drawn pulled towards the eye, over coplanar wall tops below
        // An elevator shaft is one part (tagged with its lowest floor) through every floor it
        // stops at: with one of those floors isolated it is drawn cut to that floor's storey.
        std::vector<std::string> servedFloors;
        // A stair, escalator or ramp is tagged with its lower floor; with its upper floor
        // isolated it is drawn whole too, so the opening it climbs through is not an empty hole.
        std::string upperFloor;
    };
    // The storey of a floor in absolute z: from the bottom of its slab to its height.
    struct Storey {
        float low = 0.0f;
        float high = 0.0f;
    };
    struct Bounds {
        QVector3D low{1e9f, 1e9f, 1e9f};
        QVector3D high{-1e9f, -1e9f, -1e9f};
        void add(const QVector3D& p);
        bool empty() const { return low.x() > high.x(); }
    };
    void upload();
    // Bounding sphere of what is shown: the isolated floor, or the whole building.
    void updateShownSphere();
    // Places the target and distance so that all that is drawn fills the view from the current angles.
    void frameShownPart();
    // Whether the range is drawn with the current isolation, and cut to which storey (if any).
    bool shown(const Range& range) const;
    const Storey* cutTo(const Range& range) const;
    float aspect() const;
    QVector3D towardsEye() const;  // unit vector from the target to the eye

    std::vector<float> m_vertices;  // position, normal, rgba: 10 floats per vertex
    std::vector<Range> m_ranges;
    Bounds m_buildingBounds;
    std::map<std::string, Bounds> m_floorBounds;
    std::map<std::string, Storey> m_storeys;
    bool m_dirty = false;
    bool m_framed = false;  // the camera distance suits the building's size
    std::string m_isolated;
    QVector3D m_centre;        // the orbit's target
    QVector3D m_sphereCentre;  // of what is shown, with m_radius
    float m_radius = 10.0f;
    float m_yaw = -35.0f;
    float m_pitch = 35.0f;
    float m_distance = 30.0f;
    QPoint m_lastMouse;
    QOpenGLShaderProgram m_program;
    QOpenGLBuffer m_buffer{QOpenGLBuffer::VertexBuffer};
};

}  // namespace libfloor::editor
