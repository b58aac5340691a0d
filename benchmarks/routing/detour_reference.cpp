// SPDX-License-Identifier: GPL-3.0-or-later
#include "detour_reference.hpp"

#include <DetourNavMesh.h>
#include <DetourNavMeshBuilder.h>
#include <DetourNavMeshQuery.h>
#include <Recast.h>

#include <chrono>
#include <cmath>
#include <vector>

namespace libfloor::bench {
namespace {

constexpr int kMaxPathPolygons = 8192;
constexpr int kMaxStraightPoints = 4096;
constexpr int kMaxSearchNodes = 65535;  // Detour's limit (node indices are 16 bits)
constexpr unsigned short kWalkFlag = 1;

template <class T, void (*Free)(T*)>
struct RecastPtr {
    T* p = nullptr;
    explicit RecastPtr(T* value) : p(value) {}
    ~RecastPtr() { Free(p); }
    RecastPtr(const RecastPtr&) = delete;
    RecastPtr& operator=(const RecastPtr&) = delete;
    T& operator*() const { return *p; }
    T* operator->() const { return p; }
};

}  // namespace

struct DetourReference::State {
    dtNavMesh* navMesh = nullptr;
    dtNavMeshQuery* query = nullptr;
    std::vector<dtPolyRef> path = std::vector<dtPolyRef>(kMaxPathPolygons);
    std::vector<float> straight = std::vector<float>(3 * kMaxStraightPoints);
    dtQueryFilter filter;

    ~State() {
        dtFreeNavMeshQuery(query);
        dtFreeNavMesh(navMesh);
    }
};

DetourReference::DetourReference() : m_state(std::make_unique<State>()) {}
DetourReference::~DetourReference() = default;

DetourBuild DetourReference::build(const BuildingMesh& mesh, const DetourSettings& settings) {
    DetourBuild result;
    // Building (x, y, z) with z up -> Recast (x, z, -y), the frame the OBJ export writes.
    std::vector<float> vertices;
    std::vector<int> triangles;
    for (const MeshPart& part : mesh.parts) {
        const int base = static_cast<int>(vertices.size() / 3);
        for (const Vec3& v : part.vertices) {
            vertices.push_back(static_cast<float>(v.x));
            vertices.push_back(static_cast<float>(v.z));
            vertices.push_back(static_cast<float>(-v.y));
        }
        for (const auto& t : part.triangles)
            for (std::uint32_t i : t) triangles.push_back(base + static_cast<int>(i));
    }
    const int vertexCount = static_cast<int>(vertices.size() / 3), triangleCount = static_cast<int>(triangles.size() / 3);
    if (triangleCount == 0) {
        result.error = "the building has no triangles";
        return result;
    }

    const auto t0 = std::chrono::steady_clock::now();
    rcContext context(false);
    rcConfig config{};
    config.cs = static_cast<float>(settings.cellSize);
    config.ch = static_cast<float>(settings.cellHeight);
    config.walkableSlopeAngle = static_cast<float>(settings.maxSlopeDegrees);
    config.walkableHeight = static_cast<int>(std::ceil(settings.agentHeight / settings.cellHeight));
    config.walkableClimb = static_cast<int>(std::floor(settings.agentMaxClimb / settings.cellHeight));
    config.walkableRadius = static_cast<int>(std::ceil(settings.agentRadius / settings.cellSize));
    config.maxEdgeLen = settings.maxEdgeLength > 0.0 ? static_cast<int>(settings.maxEdgeLength / settings.cellSize) : 0;
    config.maxSimplificationError = 1.3f;
    config.minRegionArea = 8 * 8;
    config.mergeRegionArea = 20 * 20;
    config.maxVertsPerPoly = settings.maxVerticesPerPolygon;
    config.detailSampleDist = static_cast<float>(6.0 * settings.cellSize);
    config.detailSampleMaxError = static_cast<float>(settings.cellHeight);
    rcCalcBounds(vertices.data(), vertexCount, config.bmin, config.bmax);
    rcCalcGridSize(config.bmin, config.bmax, config.cs, &config.width, &config.height);

    RecastPtr<rcHeightfield, rcFreeHeightField> solid(rcAllocHeightfield());
    if (!solid.p || !rcCreateHeightfield(&context, *solid, config.width, config.height, config.bmin, config.bmax, config.cs, config.ch)) {
        result.error = "rcCreateHeightfield failed";
        return result;
    }
    std::vector<unsigned char> areas(static_cast<std::size_t>(triangleCount), 0);
    rcMarkWalkableTriangles(&context, config.walkableSlopeAngle, vertices.data(), vertexCount, triangles.data(), triangleCount, areas.data());
    if (!rcRasterizeTriangles(&context, vertices.data(), vertexCount, triangles.data(), areas.data(), triangleCount, *solid, config.walkableClimb)) {
        result.error = "rcRasterizeTriangles failed";
        return result;
    }
    rcFilterLowHangingWalkableObstacles(&context, config.walkableClimb, *solid);
    rcFilterLedgeSpans(&context, config.walkableHeight, config.walkableClimb, *solid);
    rcFilterWalkableLowHeightSpans(&context, config.walkableHeight, *solid);

    RecastPtr<rcCompactHeightfield, rcFreeCompactHeightfield> compact(rcAllocCompactHeightfield());
    if (!compact.p || !rcBuildCompactHeightfield(&context, config.walkableHeight, config.walkableClimb, *solid, *compact)) {
        result.error = "rcBuildCompactHeightfield failed";
        return result;
    }
    if (!rcErodeWalkableArea(&context, config.walkableRadius, *compact) || !rcBuildDistanceField(&context, *compact) ||
        !rcBuildRegions(&context, *compact, 0, config.minRegionArea, config.mergeRegionArea)) {
        result.error = "rcErodeWalkableArea / rcBuildDistanceField / rcBuildRegions failed";
        return result;
    }
    RecastPtr<rcContourSet, rcFreeContourSet> contours(rcAllocContourSet());
    if (!contours.p || !rcBuildContours(&context, *compact, config.maxSimplificationError, config.maxEdgeLen, *contours)) {
        result.error = "rcBuildContours failed";
        return result;
    }
    RecastPtr<rcPolyMesh, rcFreePolyMesh> polyMesh(rcAllocPolyMesh());
    if (!polyMesh.p || !rcBuildPolyMesh(&context, *contours, config.maxVertsPerPoly, *polyMesh)) {
        result.error = "rcBuildPolyMesh failed";
        return result;
    }
    RecastPtr<rcPolyMeshDetail, rcFreePolyMeshDetail> detail(rcAllocPolyMeshDetail());
    if (!detail.p || !rcBuildPolyMeshDetail(&context, *polyMesh, *compact, config.detailSampleDist, config.detailSampleMaxError, *detail)) {
        result.error = "rcBuildPolyMeshDetail failed";
        return result;
    }
    // The default query filter passes only polygons with a flag set.
    for (int i = 0; i < polyMesh->npolys; ++i)
        if (polyMesh->areas[i] == RC_WALKABLE_AREA) polyMesh->flags[i] = kWalkFlag;

    dtNavMeshCreateParams params{};
    params.verts = polyMesh->verts;
    params.vertCount = polyMesh->nverts;
    params.polys = polyMesh->polys;
    params.polyAreas = polyMesh->areas;
    params.polyFlags = polyMesh->flags;
    params.polyCount = polyMesh->npolys;
    params.nvp = polyMesh->nvp;
    params.detailMeshes = detail->meshes;
    params.detailVerts = detail->verts;
    params.detailVertsCount = detail->nverts;
    params.detailTris = detail->tris;
    params.detailTriCount = detail->ntris;
    params.walkableHeight = static_cast<float>(settings.agentHeight);
    params.walkableRadius = static_cast<float>(settings.agentRadius);
    params.walkableClimb = static_cast<float>(settings.agentMaxClimb);
    rcVcopy(params.bmin, polyMesh->bmin);
    rcVcopy(params.bmax, polyMesh->bmax);
    params.cs = config.cs;
    params.ch = config.ch;
    params.buildBvTree = true;
    unsigned char* data = nullptr;
    int dataSize = 0;
    if (!dtCreateNavMeshData(&params, &data, &dataSize)) {
        result.error = "dtCreateNavMeshData failed (" + std::to_string(polyMesh->nverts) + " vertices, at most 65535)";
        return result;
    }
    m_state->navMesh = dtAllocNavMesh();
    if (!m_state->navMesh || dtStatusFailed(m_state->navMesh->init(data, dataSize, DT_TILE_FREE_DATA))) {
        dtFree(data);
        result.error = "dtNavMesh::init failed";
        return result;
    }
    m_state->query = dtAllocNavMeshQuery();
    if (!m_state->query || dtStatusFailed(m_state->query->init(m_state->navMesh, kMaxSearchNodes))) {
        result.error = "dtNavMeshQuery::init failed";
        return result;
    }
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    result.ok = true;
    result.bytes = static_cast<std::size_t>(dataSize);
    result.polygons = polyMesh->npolys;
    return result;
}

DetourPath DetourReference::findPath(double fromX, double fromY, double fromZ, double toX, double toY, double toZ) {
    DetourPath result;
    State& s = *m_state;
    if (!s.query) return result;
    const float start[3] = {static_cast<float>(fromX), static_cast<float>(fromZ), static_cast<float>(-fromY)};
    const float end[3] = {static_cast<float>(toX), static_cast<float>(toZ), static_cast<float>(-toY)};
    const float halfExtents[3] = {1.0f, 1.0f, 1.0f};  // under half a storey: never snaps to the next floor
    dtPolyRef startRef = 0, endRef = 0;
    float startOn[3], endOn[3];
    if (dtStatusFailed(s.query->findNearestPoly(start, halfExtents, &s.filter, &startRef, startOn)) || !startRef) return result;
    if (dtStatusFailed(s.query->findNearestPoly(end, halfExtents, &s.filter, &endRef, endOn)) || !endRef) return result;
    int pathCount = 0;
    const dtStatus status = s.query->findPath(startRef, endRef, startOn, endOn, &s.filter, s.path.data(), &pathCount, kMaxPathPolygons);
    if (dtStatusFailed(status) || pathCount == 0) return result;
    result.partial = dtStatusDetail(status, DT_PARTIAL_RESULT) || s.path[static_cast<std::size_t>(pathCount - 1)] != endRef;
    int straightCount = 0;
    s.query->findStraightPath(startOn, endOn, s.path.data(), pathCount, s.straight.data(), nullptr, nullptr, &straightCount,
                              kMaxStraightPoints);
    result.corners = static_cast<std::size_t>(straightCount);
    for (int i = 1; i < straightCount; ++i) {
        const float* a = &s.straight[static_cast<std::size_t>(3 * (i - 1))];
        const float* b = &s.straight[static_cast<std::size_t>(3 * i)];
        result.length += std::sqrt(double(b[0] - a[0]) * (b[0] - a[0]) + double(b[1] - a[1]) * (b[1] - a[1]) + double(b[2] - a[2]) * (b[2] - a[2]));
    }
    result.found = !result.partial && straightCount > 0;
    return result;
}

}  // namespace libfloor::bench
