// SPDX-License-Identifier: GPL-3.0-or-later
#include "gui/built_map.hpp"

#include <algorithm>

namespace libfloor::editor {

namespace {

QPolygonF sceneTriangle(const rt::NavMeshView& mesh, const rt::NavTriangle& t) {
    QPolygonF polygon;
    for (std::uint32_t v : t.v) polygon << QPointF(mesh.vertices[v].x, -mesh.vertices[v].y);
    return polygon;
}

// The floor's mesh triangles, each coloured by the mean of a value at its three corners.
template <typename ValueAtVertex>
std::vector<std::pair<QPolygonF, QColor>> colouredTriangles(const rt::NavMeshView& mesh, int floor, ValueAtVertex valueAt,
                                                            QColor (*colour)(double)) {
    std::vector<std::pair<QPolygonF, QColor>> cells;
    for (const rt::NavTriangle& t : mesh.triangles) {
        if (t.floor != floor) continue;
        double sum = 0.0;
        for (std::uint32_t v : t.v) sum += valueAt(v);
        cells.emplace_back(sceneTriangle(mesh, t), colour(sum / 3.0));
    }
    return cells;
}

}  // namespace

std::vector<QPolygonF> BuiltMap::navTriangles(const std::string& floorId) const {
    std::vector<QPolygonF> triangles;
    const int floor = ok ? bundle.floorIndex(floorId) : -1;
    if (floor < 0) return triangles;
    const rt::NavMeshView& mesh = bundle.navMesh();
    for (const rt::NavTriangle& t : mesh.triangles)
        if (t.floor == floor) triangles.push_back(sceneTriangle(mesh, t));
    return triangles;
}

std::vector<QPointF> BuiltMap::gridPoints(const std::string& floorId) const {
    std::vector<QPointF> points;
    const int floor = ok && bundle.hasNavGrid() ? bundle.floorIndex(floorId) : -1;
    if (floor < 0) return points;
    const rt::NavGridView& grid = bundle.navGrid();
    for (const rt::NavGridVertex& v : grid.vertices) {
        if (v.floorIndex != floor) continue;
        const double x = (grid.header.originXCm + v.xCm) / 100.0;
        const double y = (grid.header.originYCm + v.yCm) / 100.0;
        points.emplace_back(x, -y);
    }
    return points;
}

std::vector<std::pair<QPolygonF, QColor>> BuiltMap::heatmap(const std::string& floorId,
                                                           const std::string& accessPointId) const {
    const int floor = ok ? bundle.floorIndex(floorId) : -1;
    const auto& aps = bundle.accessPoints();
    const auto ap = std::find_if(aps.begin(), aps.end(), [&](const rt::BundleAccessPoint& a) { return a.id == accessPointId; });
    const rt::WifiPredictionView& predictions = bundle.meshPredictions();
    if (floor < 0 || ap == aps.end() || predictions.pointCount == 0) return {};
    const auto apIndex = static_cast<std::uint32_t>(ap - aps.begin());
    return colouredTriangles(bundle.navMesh(), floor, [&](std::uint32_t v) { return predictions.at(v, apIndex); }, rssiColour);
}

std::vector<int> BuiltMap::audibleAccessPoints(double thresholdDbm) const {
    const rt::WifiPredictionView& predictions = bundle.meshPredictions();
    std::vector<int> counts(ok ? predictions.pointCount : 0, 0);
    // Values below the bundle's threshold are not stored, so counting the stored ones is enough.
    for (std::uint32_t p = 0; p < counts.size(); ++p)
        for (std::uint32_t k = predictions.pointStart[p]; k < predictions.pointStart[p + 1]; ++k)
            if (predictions.rssi[k] >= thresholdDbm) ++counts[p];
    return counts;
}

std::vector<std::pair<QPolygonF, QColor>> BuiltMap::coverage(const std::string& floorId, double thresholdDbm) const {
    const int floor = ok ? bundle.floorIndex(floorId) : -1;
    if (floor < 0 || bundle.meshPredictions().pointCount == 0) return {};
    const std::vector<int> counts = audibleAccessPoints(thresholdDbm);
    return colouredTriangles(bundle.navMesh(), floor,
                             [&](std::uint32_t v) { return v < counts.size() ? counts[v] : 0.0; }, coverageColour);
}

QColor coverageColour(double accessPoints) {
    const double t = std::clamp(accessPoints / kGoodCoverage, 0.0, 1.0);
    return QColor::fromHsvF(static_cast<float>(0.33 * t), 0.85f, 0.95f);
}

QColor rssiColour(double dbm) {
    const double t = std::clamp((dbm + 100.0) / 70.0, 0.0, 1.0);
    return QColor::fromHsvF(static_cast<float>(0.66 * (1.0 - t)), 0.85f, 0.95f);
}

}  // namespace libfloor::editor
