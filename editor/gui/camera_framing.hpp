// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The 3D view's camera: how far back it stands to show the building whole, and the near and far
// planes. The planes hug the building's bounding sphere rather than reaching from just in front of
// the camera to far beyond the building, so that the depth buffer's precision goes to the
// building (a near plane close to the eye spends most of it on empty space, and surfaces a few
// centimetres apart start to flicker through each other).

#include <QVector3D>

#include <vector>

namespace libfloor::editor {

struct DepthRange {
    float nearPlane = 0.1f;
    float farPlane = 100.0f;
};

// The distance from `centre`, along `towardsEye` (a unit vector from the centre to the eye; `up`
// is the world's up), at which every one of `points` lies inside the view (vertical field of view
// `fovYDegrees`, width / height `aspect`), with a small margin. Framing the points themselves
// rather than their bounding sphere or box keeps a long, flat or L-shaped building large.
float framingDistance(const std::vector<QVector3D>& points, const QVector3D& centre, const QVector3D& towardsEye,
                      const QVector3D& up, float fovYDegrees, float aspect);

// Where the camera looks and how far back it stands so that `points`, seen from `towardsEye`,
// fill the view and sit in its middle (the picture of a building seen at an angle is lopsided
// about the building's centre, so the target moves across the line of sight to balance it).
struct CameraFrame {
    QVector3D target;
    float distance = 1.0f;
};
CameraFrame frameView(const std::vector<QVector3D>& points, const QVector3D& towardsEye, const QVector3D& up,
                      float fovYDegrees, float aspect);

// Near and far planes that contain a sphere of `radius` seen from `distance` (from its centre);
// when the camera is inside or close to the sphere, the near plane stays at a thousandth of the far plane.
DepthRange depthRange(float distance, float radius);

}  // namespace libfloor::editor
