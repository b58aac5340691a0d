// SPDX-License-Identifier: Apache-2.0
#pragma once

// The navigation prior of the localizer (thesis 3.6.3 step 5, weight (3.43) with κdest): how far
// every point of the building is from the chosen destination, computed once per destination and
// then read per particle by barycentric interpolation of per-vertex values.
//
// The thesis runs the funnel algorithm once per mesh vertex. Here one Dijkstra from the
// destination over the mesh vertices does the same job: a vertex is reached either along a mesh
// edge or, when the straight line from its predecessor's own predecessor is on the mesh, along
// that line (any-angle relaxation), so the values follow straight lines through open space and
// bend only at corners, like string-pulled paths, at the cost of one search.
//
// Values are walking-equivalent metres: travel time under the profile times the walking speed,
// so a metre of floor counts 1, a metre of stairs more, an elevator ride its waiting and ride
// time. Only comparisons between positions matter for (3.43).

#include <libfloor_rt/nav_mesh_locator.hpp>
#include <libfloor_rt/routing/router.hpp>

#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <vector>

namespace libfloor::rt {

inline constexpr double kUnreachable = std::numeric_limits<double>::infinity();

class DestinationField {
public:
    // The field towards `destination` for a profile and closures (query.from is not used). The
    // field keeps a pointer to the router: the router must outlive it.
    static DestinationField compute(const Router& router, const RouteQuery& destination);

    bool ok() const noexcept { return m_status == RouteStatus::Ok; }
    RouteStatus status() const noexcept { return m_status; }
    const std::string& message() const noexcept { return m_message; }

    // Walking-equivalent metres from a point on a triangle to the destination; kUnreachable when
    // the triangle cannot reach it. Each corner of the triangle knows the point its own shortest
    // path heads for straight (the destination, a corner, an elevator); the value is the
    // shortest of "straight to that point, then on" over the three, checking that the point is
    // in sight only where the corners disagree (near corners of walls). Inside the destination's
    // triangle: the straight distance.
    double distanceAt(const NavLocation& location) const noexcept;
    double distanceAt(std::uint32_t triangle, double x, double y) const noexcept;

    // Per mesh vertex (index = NavMeshView::vertices), kUnreachable where none.
    std::span<const float> vertexDistances() const noexcept { return m_vertex; }
    const NavLocation& destination() const noexcept { return m_destination; }

private:
    const Router* m_router = nullptr;
    RouteProfile m_profile = RouteProfile::Default;
    RouteStatus m_status = RouteStatus::BadQuery;
    std::string m_message;
    NavLocation m_destination;
    std::vector<float> m_vertex;
    // Per vertex: the node its path heads for straight; nodes >= vertex count are elevator stops
    // (their anchors) and then the destination, with their values in m_nodeCost.
    std::vector<std::uint32_t> m_pivot;
    std::vector<double> m_nodeCost;
    std::vector<bool> m_allowed;

    struct Pivot {
        double x, y, z, cost;
    };
    Pivot pivotOf(std::uint32_t vertex) const noexcept;
};

}  // namespace libfloor::rt
