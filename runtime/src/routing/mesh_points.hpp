// SPDX-License-Identifier: Apache-2.0
#pragma once

// Mesh vertices and triangle centroids in double precision (the records store float32).

#include <libfloor_rt/nav_mesh.hpp>

#include <cstdint>

namespace libfloor::rt::detail {

struct MeshPoint {
    double x = 0.0;
    double y = 0.0;
    double z = 0.0;
};

inline MeshPoint vertexPoint(const NavMeshView& mesh, std::uint32_t v) {
    const NavVertex& p = mesh.vertices[v];
    return {static_cast<double>(p.x), static_cast<double>(p.y), static_cast<double>(p.z)};
}

inline MeshPoint centroid(const NavMeshView& mesh, std::uint32_t triangle) {
    const NavTriangle& t = mesh.triangles[triangle];
    const MeshPoint a = vertexPoint(mesh, t.v[0]), b = vertexPoint(mesh, t.v[1]), c = vertexPoint(mesh, t.v[2]);
    return {(a.x + b.x + c.x) / 3.0, (a.y + b.y + c.y) / 3.0, (a.z + b.z + c.z) / 3.0};
}

}  // namespace libfloor::rt::detail
