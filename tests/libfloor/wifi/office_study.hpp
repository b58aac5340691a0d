// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The office sample with its Wi-Fi models fitted to its 40 reference measurements, and the
// vertices and triangles of its navigation mesh as prediction points: the set-up of the
// interpolation tests.

#include <libfloor/io/floorplan_json.hpp>
#include <libfloor/nav/nav_mesh.hpp>
#include <libfloor/nav/walkable_surface.hpp>
#include <libfloor/wifi/fit_report.hpp>
#include <libfloor/wifi/interpolation_error.hpp>
#include <libfloor/wifi/propagation_model.hpp>

#include <optional>
#include <string>
#include <vector>

namespace libfloor::testing {

inline std::optional<Building> loadOfficeSample() {
    LoadResult loaded = loadFloorplan(std::string(FLOOR_SOURCE_DIR) + "/samples/office/office.floorplan.json");
    return std::move(loaded.building);
}

// Fits the kinds on every reference (no split) and compiles them for every access point.
inline std::vector<AccessPointModel> fittedModels(Building& building, const WifiEnvironment& environment,
                                                  WifiModelKind kind) {
    WifiFitRequest request;
    request.kinds = {kind};
    request.split = ReferenceSplitMode::None;
    fitWifiModels(building, request);
    std::vector<AccessPointModel> models;
    for (std::size_t i = 0; i < building.accessPoints.size(); ++i) {
        std::vector<Diagnostic> diagnostics;
        if (auto m = compileAccessPointModel(environment, building, i, kind, diagnostics)) models.push_back(*m);
    }
    return models;
}

struct MeshPoints {
    std::vector<PredictionPoint> vertices;  // at phone height above the walking surface
    std::vector<InterpolationTriangle> triangles;
};

// A vertex shared by several floors' triangles (a stair's end) takes its first triangle's floor.
inline MeshPoints meshPoints(const NavMesh& mesh, double phoneHeight) {
    MeshPoints out;
    out.vertices.resize(mesh.vertices.size());
    std::vector<bool> seen(mesh.vertices.size(), false);
    for (const rt::NavTriangle& t : mesh.triangles) {
        InterpolationTriangle triangle;
        triangle.floor = t.floor;
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t v = t.v[k];
            triangle.vertex[static_cast<std::size_t>(k)] = v;
            if (seen[v]) continue;
            seen[v] = true;
            const rt::NavVertex& p = mesh.vertices[v];
            out.vertices[v] = {t.floor, {p.x, p.y, p.z + phoneHeight}};
        }
        out.triangles.push_back(triangle);
    }
    return out;
}

}  // namespace libfloor::testing
