// SPDX-License-Identifier: GPL-3.0-or-later
#include "geometry/stair_mesh.hpp"

#include "geometry/mesh_builder.hpp"
#include "geometry/planar.hpp"
#include "geometry/polygon_booleans.hpp"
#include "geometry/triangulation.hpp"

#include <cmath>
#include <optional>

namespace libfloor::detail {
namespace {

constexpr double kChainTolerance = 1e-3;  // m: a quad starting this close to the previous end is joined to it
constexpr double kJoinLimit = 3.0;        // corners reach at most this many widths from the shared point
constexpr double kDefaultTreadDepth = 0.3;

Vec2 lerp(Vec2 a, Vec2 b, double f) { return a + (b - a) * f; }

bool isLevel(const StairQuadOutline& quad) { return std::abs(quad.endZ - quad.startZ) < 1e-6; }

}  // namespace

int treadCount(double run, double treadDepth) {
    // The small allowance keeps 3.0 / 0.3 at 10 treads despite rounding.
    return std::max(1, static_cast<int>(std::ceil(run / treadDepth - 1e-9)));
}

std::vector<StairQuadOutline> joinStairQuads(const Stair& stair, const std::string& stairPointer,
                                             std::vector<Diagnostic>& diagnostics) {
    std::vector<StairQuadOutline> outlines(stair.quads.size());
    std::vector<Vec2> directions(stair.quads.size());
    for (std::size_t i = 0; i < stair.quads.size(); ++i) {
        const StairQuad& quad = stair.quads[i];
        const Vec2 start = xy(quad.start);
        const Vec2 end = xy(quad.end);
        if (!isFinite(quad.start) || !isFinite(quad.end) || !std::isfinite(quad.width) || quad.width <= 0.0 ||
            distance(start, end) < 1e-6) {
            diagnostics.push_back({Severity::Warning, "stair-bad-quad", stair.id,
                                   stairPointer + "/quads/" + std::to_string(i), 0, 0,
                                   "quad " + std::to_string(i) + " of stair '" + stair.id +
                                       "' has no horizontal length, no positive width or a non-finite point; it is left out",
                                   "give the quad two different points and a positive width"});
            continue;
        }
        const Vec2 direction = normalized(end - start);
        const Vec2 side = perpendicularLeft(direction) * (0.5 * quad.width);
        directions[i] = direction;
        outlines[i] = {true, {start - side, end - side, end + side, start + side}, quad.start.z, quad.end.z};
    }
    // Join neighbours at their shared point: both side lines meet at a common corner.
    for (std::size_t i = 0; i + 1 < stair.quads.size(); ++i) {
        StairQuadOutline& a = outlines[i];
        StairQuadOutline& b = outlines[i + 1];
        if (!a.usable || !b.usable || distance(xy(stair.quads[i].end), xy(stair.quads[i + 1].start)) > kChainTolerance) {
            continue;
        }
        auto right = intersectLines(a.corners[0], directions[i], b.corners[0], directions[i + 1], 1e-6);
        auto left = intersectLines(a.corners[3], directions[i], b.corners[3], directions[i + 1], 1e-6);
        const Vec2 joint = xy(stair.quads[i].end);
        const double limit = kJoinLimit * std::max(stair.quads[i].width, stair.quads[i + 1].width);
        if (!right || !left) {
            // Straight on: share the corners of the first quad's end.
            b.corners[0] = a.corners[1];
            b.corners[3] = a.corners[2];
            continue;
        }
        if (distance(*right, joint) > limit || distance(*left, joint) > limit) {
            continue;  // too sharp a turn: the quads keep their square ends
        }
        StairQuadOutline joinedA = a;
        StairQuadOutline joinedB = b;
        joinedA.corners[1] = joinedB.corners[0] = *right;
        joinedA.corners[2] = joinedB.corners[3] = *left;
        auto valid = [](const StairQuadOutline& q) {
            const Ring ring(q.corners.begin(), q.corners.end());
            return signedArea(ring) > 0.0 && isSimplePolygon(ring);
        };
        if (valid(joinedA) && valid(joinedB)) {
            a = joinedA;
            b = joinedB;
        }
    }
    return outlines;
}

namespace {

// What of a level-topped box over `corners` stays when its top z (absolute) is the walking surface
// of slabs that cover part of it; nullopt when no such slab touches it (the box stays whole).
std::optional<std::vector<PolygonWithHoles>> partNotUnderSlabs(const std::array<Vec2, 4>& corners, double z,
                                                               const std::vector<SlabArea>& slabs) {
    constexpr double kLevelEpsilon = 1e-9;  // m
    const Ring ring(corners.begin(), corners.end());
    std::vector<PolygonWithHoles> covering;
    for (const SlabArea& slab : slabs) {
        if (std::abs(slab.topZ - z) <= kLevelEpsilon && coveredArea(slab, ring) > kSliverArea) {
            covering.insert(covering.end(), slab.pieces.begin(), slab.pieces.end());
        }
    }
    if (covering.empty()) {
        return std::nullopt;
    }
    return subtractAreas(ring, covering);
}

}  // namespace

MeshPart buildStair(const Stair& stair, const std::string& stairPointer, double lowerElevation,
                    const GeometryOptions& options, const std::vector<SlabArea>& slabs,
                    std::vector<Diagnostic>& diagnostics) {
    MeshPart part;
    part.floorId = stair.lowerFloor;
    part.meshClass = stair.kind == StairKind::Escalator ? MeshClass::Escalator : MeshClass::Stair;
    part.elementId = stair.id;
    part.material = stair.kind == StairKind::Escalator ? WallMaterial::Metal : WallMaterial::Concrete;
    double treadDepth = stair.treadDepth;
    if (!std::isfinite(treadDepth) || treadDepth <= 0.0) {
        diagnostics.push_back({Severity::Warning, "stair-bad-tread-depth", stair.id, stairPointer + "/treadDepth", 0, 0,
                               "stair '" + stair.id + "' has a tread depth that is not positive; 0.3 m is used",
                               "give the stair a positive treadDepth"});
        treadDepth = kDefaultTreadDepth;
    }
    MeshBuilder mesh(part);
    auto at = [&](Vec2 p, double z) { return Vec3{p.x, p.y, lowerElevation + z}; };
    const std::vector<StairQuadOutline> outlines = joinStairQuads(stair, stairPointer, diagnostics);
    for (std::size_t q = 0; q < outlines.size(); ++q) {
        const StairQuadOutline& quad = outlines[q];
        if (!quad.usable) {
            continue;
        }
        const auto& [sr, er, el, sl] = quad.corners;
        if (stair.kind == StairKind::Stair && !isLevel(quad)) {
            // Treads: the quad's sides interpolated, each tread a box one riser high.
            // The run is the author's centre line; joins only move the corners.
            const double run = distance(xy(stair.quads[q].start), xy(stair.quads[q].end));
            const int count = treadCount(run, treadDepth);
            const double rise = quad.endZ - quad.startZ;
            const double riser = std::abs(rise) / count;
            for (int k = 0; k < count; ++k) {
                const double f0 = static_cast<double>(k) / count;
                const double f1 = static_cast<double>(k + 1) / count;
                // Going up, a tread's top is the height after its riser; going down, before it.
                const double top = quad.startZ + rise * (rise > 0.0 ? f1 : f0);
                const std::array<Vec2, 4> corners{lerp(sr, er, f0), lerp(sr, er, f1), lerp(sl, el, f1), lerp(sl, el, f0)};
                if (auto rest = partNotUnderSlabs(corners, lowerElevation + top, slabs)) {
                    for (const PolygonWithHoles& piece : *rest) {
                        appendExtrusion(mesh, piece, lowerElevation + top - riser, lowerElevation + top);
                    }
                    continue;
                }
                mesh.beginSolid();
                mesh.hexahedron({at(corners[0], top - riser), at(corners[1], top - riser), at(corners[2], top - riser),
                                 at(corners[3], top - riser)},
                                {at(corners[0], top), at(corners[1], top), at(corners[2], top), at(corners[3], top)});
            }
            continue;
        }
        if (isLevel(quad) && stair.kind != StairKind::Escalator) {
            if (auto rest = partNotUnderSlabs(quad.corners, lowerElevation + quad.startZ, slabs)) {
                for (const PolygonWithHoles& piece : *rest) {
                    appendExtrusion(mesh, piece, lowerElevation + quad.startZ - options.stairSlabThickness,
                                    lowerElevation + quad.startZ);
                }
                continue;
            }
        }
        // Landings, ramps and escalators: one box whose top follows the quad's slope.
        const double depth = stair.kind == StairKind::Escalator ? options.escalatorDepth : options.stairSlabThickness;
        mesh.beginSolid();
        mesh.hexahedron({at(sr, quad.startZ - depth), at(er, quad.endZ - depth), at(el, quad.endZ - depth),
                         at(sl, quad.startZ - depth)},
                        {at(sr, quad.startZ), at(er, quad.endZ), at(el, quad.endZ), at(sl, quad.startZ)});
    }
    return part;
}

}  // namespace libfloor::detail
