// SPDX-License-Identifier: Apache-2.0
#pragma once

// Uniform samples on the navigation mesh (thesis 3.38-3.40): a triangle with probability
// proportional to its area, then a point in it from two uniform numbers, reflecting instead of
// rejecting when u + v > 1. The caller supplies the uniform numbers (its own seeded generator).

#include <libfloor_rt/nav_mesh.hpp>
#include <libfloor_rt/nav_mesh_locator.hpp>

#include <cstdint>
#include <span>
#include <vector>

namespace libfloor::rt {

// A point on one triangle from u, v in [0, 1).
NavLocation samplePointOnTriangle(const NavMeshView& mesh, std::uint32_t triangle, double u, double v);

// One of `candidates` with probability proportional to its area, from `pick` in [0, 1).
std::uint32_t pickTriangleByArea(const NavMeshView& mesh, std::span<const std::uint32_t> candidates, double pick);

class NavMeshSampler {
public:
    explicit NavMeshSampler(NavMeshView mesh);

    // The whole mesh, uniformly by area: `pick` chooses the triangle, u and v the point.
    NavLocation sample(double pick, double u, double v) const;

    double totalArea() const { return m_cumulative.empty() ? 0.0 : m_cumulative.back(); }

private:
    NavMeshView m_mesh;
    std::vector<double> m_cumulative;  // running sum of triangle areas
};

}  // namespace libfloor::rt
