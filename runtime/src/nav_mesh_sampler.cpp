// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/nav_mesh_sampler.hpp>

#include <algorithm>

namespace libfloor::rt {

NavLocation samplePointOnTriangle(const NavMeshView& mesh, std::uint32_t triangle, double u, double v) {
    if (u + v > 1.0) {  // (3.40): reflect into the triangle rather than draw again
        u = 1.0 - u;
        v = 1.0 - v;
    }
    const NavTriangle& t = mesh.triangles[triangle];
    const NavVertex& a = mesh.vertices[t.v[0]];
    const NavVertex& b = mesh.vertices[t.v[1]];
    const NavVertex& c = mesh.vertices[t.v[2]];
    NavLocation location;
    location.triangle = triangle;
    location.barycentric[0] = 1.0 - u - v;
    location.barycentric[1] = u;
    location.barycentric[2] = v;
    location.position = {a.x + u * (b.x - a.x) + v * (c.x - a.x), a.y + u * (b.y - a.y) + v * (c.y - a.y),
                         a.z + u * (b.z - a.z) + v * (c.z - a.z)};
    return location;
}

std::uint32_t pickTriangleByArea(const NavMeshView& mesh, std::span<const std::uint32_t> candidates, double pick) {
    double total = 0.0;
    for (std::uint32_t t : candidates) total += mesh.triangles[t].area;
    double target = std::clamp(pick, 0.0, 1.0) * total;
    for (std::uint32_t t : candidates) {
        target -= mesh.triangles[t].area;
        if (target < 0.0) return t;
    }
    return candidates.empty() ? 0 : candidates.back();
}

NavMeshSampler::NavMeshSampler(NavMeshView mesh) : m_mesh(mesh) {
    m_cumulative.reserve(mesh.triangles.size());
    double sum = 0.0;
    for (const NavTriangle& t : mesh.triangles) {
        sum += t.area;
        m_cumulative.push_back(sum);
    }
}

NavLocation NavMeshSampler::sample(double pick, double u, double v) const {
    if (m_cumulative.empty()) return {};
    const double target = std::clamp(pick, 0.0, 1.0) * totalArea();
    auto it = std::upper_bound(m_cumulative.begin(), m_cumulative.end(), target);
    if (it == m_cumulative.end()) --it;
    return samplePointOnTriangle(m_mesh, static_cast<std::uint32_t>(it - m_cumulative.begin()), u, v);
}

}  // namespace libfloor::rt
