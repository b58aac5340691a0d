// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Appends triangles to a MeshPart. Inside one solid, vertices at the same position are shared,
// so a closed solid shows up as edges used by exactly two triangles; separate solids of one
// part (the treads of a stair) keep their own vertices.

#include <libfloor/geometry/building_mesh.hpp>

#include <array>
#include <cstdint>
#include <map>

namespace libfloor::detail {

class MeshBuilder {
public:
    explicit MeshBuilder(MeshPart& part) : m_part(part) {}

    // Later vertices are no longer merged with earlier ones.
    void beginSolid() { m_index.clear(); }

    std::uint32_t vertex(Vec3 position);
    // Counter-clockwise seen from outside; triangles with repeated corners are skipped.
    void triangle(Vec3 a, Vec3 b, Vec3 c);
    // a, b, c, d counter-clockwise seen from outside; split along a–c.
    void quad(Vec3 a, Vec3 b, Vec3 c, Vec3 d);
    // A vertical quad over the 2D edge from→to between z0 and z1, facing right of from→to
    // (outside of a counter-clockwise outline).
    void verticalQuad(Vec2 from, Vec2 to, double z0, double z1);
    // A closed box-like solid: bottom corners counter-clockwise seen from above, top corners
    // above them in the same order (8 vertices, 12 triangles).
    void hexahedron(const std::array<Vec3, 4>& bottom, const std::array<Vec3, 4>& top);

private:
    MeshPart& m_part;
    std::map<std::array<double, 3>, std::uint32_t> m_index;
};

}  // namespace libfloor::detail
