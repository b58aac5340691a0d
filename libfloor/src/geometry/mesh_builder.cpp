// SPDX-License-Identifier: GPL-3.0-or-later
#include "geometry/mesh_builder.hpp"

namespace libfloor::detail {

std::uint32_t MeshBuilder::vertex(Vec3 position) {
    // +0.0 and -0.0 compare equal, so they share a vertex as they should.
    const std::array<double, 3> key{position.x, position.y, position.z};
    auto [it, inserted] = m_index.try_emplace(key, static_cast<std::uint32_t>(m_part.vertices.size()));
    if (inserted) {
        m_part.vertices.push_back(position);
    }
    return it->second;
}

void MeshBuilder::triangle(Vec3 a, Vec3 b, Vec3 c) {
    const std::uint32_t ia = vertex(a);
    const std::uint32_t ib = vertex(b);
    const std::uint32_t ic = vertex(c);
    if (ia == ib || ib == ic || ia == ic) {
        return;
    }
    m_part.triangles.push_back({ia, ib, ic});
}

void MeshBuilder::quad(Vec3 a, Vec3 b, Vec3 c, Vec3 d) {
    triangle(a, b, c);
    triangle(a, c, d);
}

void MeshBuilder::verticalQuad(Vec2 from, Vec2 to, double z0, double z1) {
    quad({from.x, from.y, z0}, {to.x, to.y, z0}, {to.x, to.y, z1}, {from.x, from.y, z1});
}

void MeshBuilder::hexahedron(const std::array<Vec3, 4>& bottom, const std::array<Vec3, 4>& top) {
    quad(bottom[0], bottom[3], bottom[2], bottom[1]);
    quad(top[0], top[1], top[2], top[3]);
    for (std::size_t i = 0; i < 4; ++i) {
        const std::size_t j = (i + 1) % 4;
        quad(bottom[i], bottom[j], top[j], top[i]);
    }
}

}  // namespace libfloor::detail
