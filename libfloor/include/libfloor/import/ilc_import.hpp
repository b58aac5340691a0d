// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Importers for the Microsoft Indoor Location Competition 2.0 data layout
// (../shared/data/msilc-site1/README.md): one folder per floor with geojson_map.json,
// floor_info.json and floor_image.png, and walk files with Wi-Fi scans and waypoints.

#include <libfloor/diagnostics.hpp>
#include <libfloor/model/building.hpp>

#include <optional>
#include <string>
#include <vector>

namespace libfloor {

struct IlcLayoutOptions {
    std::string buildingName;                     // empty: the site name from the GeoJSON, else the folder's parent name
    WallMaterial unitWallMaterial = WallMaterial::Glass;  // shop fronts in a mall are mostly glass
    double unitWallThickness = 0.1;
    double floorHeight = 5.0;                     // floor-to-floor; sets the elevation of every floor from its name
    bool unitsWalkable = false;                   // the surveyors walked corridors only
};

struct IlcWalkOptions {
    double phoneHeight = 1.2;
    bool keepWalksWithoutWifi = false;
};

struct ImportResult {
    std::optional<Building> building;
    std::vector<Diagnostic> diagnostics;  // warnings for skipped or repaired records, errors for unreadable input
};

// Floor ids and elevations come from the folder names (B2, B1, F1, F2, ... ; F1 is elevation 0).
// Coordinates: lon/lat → Web Mercator, minus the projection of (min lon, min lat) of the
// outline, times cos(mean latitude of the outline) — exactly as the data README states.
ImportResult importIlcLayout(const std::vector<std::string>& floorDirectories, const IlcLayoutOptions& options = {});

// Adds each walk file as a ReferenceWalk on the floor named in its header (FloorName), with its
// waypoints and Wi-Fi scans. Damaged lines (e.g. two records run together) are skipped and
// counted in a warning. Returns the building with the walks added.
ImportResult importIlcWalks(Building building, const std::vector<std::string>& walkFiles, const IlcWalkOptions& options = {});

}  // namespace libfloor
