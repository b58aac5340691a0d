// SPDX-License-Identifier: GPL-3.0-or-later
#include "nav/walkable_surface_stairs.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

namespace libfloor::detail {
namespace {

constexpr double kMinQuadLength = 1e-3;       // m: shorter centre lines are dropped
constexpr double kMaxMiterCosine = -0.5;      // turns sharper than 120° are not mitered
constexpr double kParallelSine = 1e-9;

struct QuadAxis {
    Vec2 start;
    Vec2 end;
    Vec2 left;  // unit normal times half the width
    double zStart = 0.0;
    double zEnd = 0.0;
};

std::optional<Vec2> intersectLines(Vec2 p, Vec2 dp, Vec2 q, Vec2 dq) {
    const double denominator = cross(dp, dq);
    if (std::abs(denominator) < kParallelSine) return std::nullopt;
    const double t = cross(q - p, dq) / denominator;
    return p + dp * t;
}

}  // namespace

std::vector<StairQuadShape> stairQuadShapes(const Stair& stair, double lowerElevation,
                                            const std::string& pointer,
                                            std::vector<Diagnostic>& diagnostics) {
    std::vector<QuadAxis> axes;
    for (std::size_t i = 0; i < stair.quads.size(); ++i) {
        const StairQuad& quad = stair.quads[i];
        const Vec2 a = xy(quad.start);
        const Vec2 b = xy(quad.end);
        const double len = distance(a, b);
        if (!isFinite(quad.start) || !isFinite(quad.end) || !std::isfinite(quad.width) || quad.width <= 0.0 ||
            len < kMinQuadLength) {
            diagnostics.push_back({Severity::Warning, "stair-quad-degenerate", stair.id,
                                   pointer + "/quads/" + std::to_string(i), 0, 0,
                                   "stair quad " + std::to_string(i) + " has no length or width; it is left out of the walkable surface",
                                   "give the quad distinct start and end points and a positive width"});
            continue;
        }
        const Vec2 direction = (b - a) * (1.0 / len);
        axes.push_back({a, b, perpendicularLeft(direction) * (quad.width / 2.0), lowerElevation + quad.start.z,
                        lowerElevation + quad.end.z});
    }

    std::vector<StairQuadShape> shapes(axes.size());
    for (std::size_t i = 0; i < axes.size(); ++i) {
        const QuadAxis& q = axes[i];
        shapes[i].corners = {Vec3{q.start.x - q.left.x, q.start.y - q.left.y, q.zStart},
                             Vec3{q.end.x - q.left.x, q.end.y - q.left.y, q.zEnd},
                             Vec3{q.end.x + q.left.x, q.end.y + q.left.y, q.zEnd},
                             Vec3{q.start.x + q.left.x, q.start.y + q.left.y, q.zStart}};
        shapes[i].sloped = std::abs(q.zEnd - q.zStart) > 1e-6;
    }
    // Miter each joint: both quads' side lines meet at the same two points.
    for (std::size_t i = 0; i + 1 < axes.size(); ++i) {
        const QuadAxis& p = axes[i];
        const QuadAxis& n = axes[i + 1];
        const Vec2 dp = p.end - p.start;
        const Vec2 dn = n.end - n.start;
        const double cosine = dot(dp, dn) / (length(dp) * length(dn));
        if (distance(p.end, n.start) > 1e-3) {
            diagnostics.push_back({Severity::Warning, "stair-quads-not-chained", stair.id, pointer + "/quads", 0, 0,
                                   "stair quad " + std::to_string(i + 1) + " does not start where the previous one ends; the gap is not walkable",
                                   "start each quad at the end point of the previous quad"});
            continue;
        }
        if (cosine < kMaxMiterCosine) {
            diagnostics.push_back({Severity::Warning, "stair-turn-too-sharp", stair.id, pointer + "/quads", 0, 0,
                                   "stair quads " + std::to_string(i) + " and " + std::to_string(i + 1) +
                                       " turn by more than 120°; they are not joined and may overlap",
                                   "insert a landing quad across the turn"});
            continue;
        }
        const std::optional<Vec2> right = intersectLines(p.start - p.left, dp, n.start - n.left, dn);
        const std::optional<Vec2> left = intersectLines(p.start + p.left, dp, n.start + n.left, dn);
        if (!right || !left) {
            // Straight on: the shared edge is the end edge of the first quad.
            const Vec2 r = p.end - p.left;
            const Vec2 l = p.end + p.left;
            shapes[i + 1].corners[0] = {r.x, r.y, shapes[i + 1].corners[0].z};
            shapes[i + 1].corners[3] = {l.x, l.y, shapes[i + 1].corners[3].z};
            continue;
        }
        shapes[i].corners[1] = {right->x, right->y, shapes[i].corners[1].z};
        shapes[i].corners[2] = {left->x, left->y, shapes[i].corners[2].z};
        shapes[i + 1].corners[0] = {right->x, right->y, shapes[i + 1].corners[0].z};
        shapes[i + 1].corners[3] = {left->x, left->y, shapes[i + 1].corners[3].z};
    }
    return shapes;
}

}  // namespace libfloor::detail
