// SPDX-License-Identifier: GPL-3.0-or-later
#include "gui/camera_framing.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace libfloor::editor {
namespace {

constexpr float kMargin = 1.05f;               // a little air around the building
constexpr float kLargestDepthRatio = 1000.0f;  // far / near: ample for a 24-bit depth buffer

// The screen's right and up for an eye looking along -towardsEye.
struct ScreenAxes {
    QVector3D eye, right, up;
};
ScreenAxes screenAxes(const QVector3D& towardsEye, const QVector3D& up) {
    const QVector3D eye = towardsEye.normalized();
    QVector3D right = QVector3D::crossProduct(-eye, up);
    // Looking straight along `up`: any horizontal direction will do as the screen's right.
    if (right.lengthSquared() < 1e-8f) right = QVector3D::crossProduct(-eye, QVector3D(1, 0, 0));
    right.normalize();
    return {eye, right, QVector3D::crossProduct(right, -eye)};
}

}  // namespace

float framingDistance(const std::vector<QVector3D>& points, const QVector3D& centre, const QVector3D& towardsEye,
                      const QVector3D& up, float fovYDegrees, float aspect) {
    const float halfY = std::clamp(fovYDegrees, 1.0f, 170.0f) * std::numbers::pi_v<float> / 360.0f;
    const float tanY = std::tan(halfY);
    const float tanX = tanY * std::max(aspect, 0.01f);
    const auto [eye, right, screenUp] = screenAxes(towardsEye, up);
    float distance = 0.0f;
    float nearest = 0.0f;  // the largest reach of a point towards the eye
    for (const QVector3D& p : points) {
        const QVector3D v = p - centre;
        // In front of the eye by (distance - towards) and off the axis by x, y: |x| <= depth * tanX.
        const float towards = QVector3D::dotProduct(v, eye);
        const float x = std::abs(QVector3D::dotProduct(v, right)) * kMargin;
        const float y = std::abs(QVector3D::dotProduct(v, screenUp)) * kMargin;
        distance = std::max({distance, towards + x / tanX, towards + y / tanY});
        nearest = std::max(nearest, towards);
    }
    // Never at or behind the nearest point.
    return std::max({distance, nearest * kMargin, 1e-3f});
}

CameraFrame frameView(const std::vector<QVector3D>& points, const QVector3D& towardsEye, const QVector3D& up,
                      float fovYDegrees, float aspect) {
    if (points.empty()) return {};
    QVector3D low = points.front(), high = points.front();
    for (const QVector3D& p : points) {
        low = QVector3D(std::min(low.x(), p.x()), std::min(low.y(), p.y()), std::min(low.z(), p.z()));
        high = QVector3D(std::max(high.x(), p.x()), std::max(high.y(), p.y()), std::max(high.z(), p.z()));
    }
    const auto [eye, right, screenUp] = screenAxes(towardsEye, up);
    CameraFrame frame{(low + high) / 2.0f, 1.0f};
    // A few rounds of: fit, then move the target to the middle of the picture's extent.
    for (int round = 0; round < 4; ++round) {
        frame.distance = framingDistance(points, frame.target, eye, up, fovYDegrees, aspect);
        float left = 1e9f, rightmost = -1e9f, bottom = 1e9f, top = -1e9f;
        for (const QVector3D& p : points) {
            const QVector3D v = p - frame.target;
            const float depth = std::max(frame.distance - QVector3D::dotProduct(v, eye), 1e-3f);
            const float x = QVector3D::dotProduct(v, right) / depth, y = QVector3D::dotProduct(v, screenUp) / depth;
            left = std::min(left, x);
            rightmost = std::max(rightmost, x);
            bottom = std::min(bottom, y);
            top = std::max(top, y);
        }
        frame.target += right * ((left + rightmost) / 2.0f * frame.distance) + screenUp * ((bottom + top) / 2.0f * frame.distance);
    }
    frame.distance = framingDistance(points, frame.target, eye, up, fovYDegrees, aspect);
    return frame;
}

DepthRange depthRange(float distance, float radius) {
    const float reach = std::max(radius, 1e-3f) * kMargin;
    const float farPlane = std::max(distance, 0.0f) + reach;
    const float nearPlane = std::max(distance - reach, farPlane / kLargestDepthRatio);
    return {nearPlane, farPlane};
}

}  // namespace libfloor::editor
