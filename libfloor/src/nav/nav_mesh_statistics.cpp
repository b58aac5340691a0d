// SPDX-License-Identifier: GPL-3.0-or-later
#include <libfloor/nav/nav_mesh_statistics.hpp>

#include <set>

namespace libfloor {

NavMeshStatistics computeNavMeshStatistics(const NavMesh& mesh) {
    NavMeshStatistics statistics;
    constexpr int classes = rt::kNavSurfaceClassCount;
    for (std::size_t f = 0; f < mesh.floorIds.size(); ++f)
        for (int c = 0; c < classes; ++c) {
            NavMeshStatisticsRow row;
            row.floorId = mesh.floorIds[f];
            row.surfaceClass = static_cast<SurfaceClass>(c);
            std::set<std::uint32_t> vertices;
            for (const rt::NavTriangle& t : mesh.triangles) {
                if (t.floor != f || t.surfaceClass != c) continue;
                ++row.triangles;
                row.area += static_cast<double>(t.area);
                vertices.insert(t.v, t.v + 3);
            }
            if (row.triangles == 0) continue;
            row.vertices = vertices.size();
            row.bytes = row.triangles * sizeof(rt::NavTriangle) + row.vertices * sizeof(rt::NavVertex);
            statistics.area += row.area;
            statistics.rows.push_back(std::move(row));
        }
    statistics.triangles = mesh.triangles.size();
    statistics.vertices = mesh.vertices.size();
    statistics.elevatorStops = mesh.elevatorStops.size();
    std::size_t strings = 0;
    for (const std::string& s : mesh.floorIds) strings += s.size() + 1;
    for (const std::string& s : mesh.elementIds) strings += s.size() + 1;
    statistics.bytes = mesh.vertices.size() * sizeof(rt::NavVertex) + mesh.triangles.size() * sizeof(rt::NavTriangle) +
                       mesh.elevatorStops.size() * sizeof(rt::NavElevatorStop) +
                       mesh.cabinTriangles.size() * sizeof(std::uint32_t) + strings;
    return statistics;
}

}  // namespace libfloor
