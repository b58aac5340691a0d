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
    std::string buildingName;                     // empty: the name of the folder holding the floor folders
    WallMaterial unitWallMaterial = WallMaterial::Glass;  // shop fronts in a mall are mostly glass
    double unitWallThickness = 0.1;
    double floorHeight = 5.0;                     // floor-to-floor; sets the elevation of every floor from its name
    bool unitsWalkable = false;                   // the surveyors walked corridors only
    double snapTolerance = 0.02;                  // m: corners of one ring closer than this become one point
    std::string outputDirectory;                  // where the floorplan will be saved: background paths are
                                                  // written relative to it; empty: as found on disk
};

struct IlcWalkOptions {
    double phoneHeight = 1.2;
    bool keepWalksWithoutWifi = false;
    // A scan's line lists every BSSID the phone still caches, each with the time it was last
    // heard; on ILC site 1 more than half of them were heard seconds earlier, metres back along
    // the walk. true: each reading is placed at its own last-seen time (binned to readingBinMs,
    // at walking pace about a metre) and a cached copy already taken from an earlier scan of the
    // walk is dropped. false (default): every reading at its scan's time, as the file lists it.
    // Off by default: on site 1 it made the localizer's median better but its floor rate and
    // IPIN score worse, and the survey correction's cross-validation then scored the correction
    // worse than the models alone (5.91 vs 5.87 dB).
    bool readingsAtLastSeen = false;
    std::int64_t readingBinMs = 1000;
    // With readings at their scan's time: a reading last heard more than this before its scan is
    // a cached copy from an earlier scan, heard metres back along the walk, and is dropped; the
    // scan then counts the access point as not heard there, which the latest scan says it was
    // not. The same limit as the localizer's (rt::WifiObservationConfig::maxReadingAgeMs), so the
    // radio map is fitted to the readings the localizer will use. 0 keeps every reading.
    std::int64_t maxReadingAgeMs = 2000;
};

struct ImportResult {
    std::optional<Building> building;
    std::vector<Diagnostic> diagnostics;  // warnings for skipped or repaired records, errors for unreadable input
};

// Floor ids and names are the folder names (B2, B1, F1, F2, ...); elevations come from them
// (F1 = 0, Fk = (k−1)·floorHeight, Bk = −k·floorHeight; any other name gets a warning and is
// stacked above the named floors in the order given). Floors come out sorted by elevation.
//
// Coordinates: lon/lat → Web Mercator, minus the projection of (min lon, min lat) of the
// outline (the feature with type "floor", feature 0 in the data), times cos(mean latitude of
// the outline's vertices, ring-closing repeats left out) — exactly as the data README states.
// The outline's polygons become FloorPolygons with role Add (ids "<floor>-outline-<p>"), their
// interior rings role Remove ("<floor>-outline-<p>-hole-<h>"); every other feature becomes a Room
// "<floor>-unit-<n>" (n counts features from 1, in file order) with one Wall per edge of each of
// its rings ("<floor>-unit-<n>-wall-<k>"; parts of a MultiPolygon unit get "-part-<m>").
//
// Frames: every ILC floor has its own local frame with its origin at its own outline's
// south-west corner, and the walk files' waypoints are in that frame. The building frame is the
// frame of floor F1 (of the first floor given when there is no F1); each other floor is moved
// into it by a translation, the Mercator offset between the two origins times F1's scale. That
// translation is recorded as the position of the floor's background (floor_image.png, whose
// bottom-left corner is the floor's local origin); importIlcWalks reads it back from there.
// The georeference is a GeoOrigin at building-frame (0,0,0) = the (min lon, min lat) of the
// reference floor, rotation 0 (x east, y north; Building::northAngleDeg = 90).
//
// The building is set only when there are no errors; an unreadable or invalid geojson_map.json
// gives an error naming the file (and line/column or JSON pointer).
ImportResult importIlcLayout(const std::vector<std::string>& floorDirectories, const IlcLayoutOptions& options = {});

// Adds each walk file as a ReferenceWalk on the floor named in its header (FloorName), with its
// waypoints and Wi-Fi scans (regrouped by when each reading was heard, see IlcWalkOptions). Damaged lines (e.g. two records run together) are skipped and
// counted in a warning. Returns the building with the walks added.
// Each walk becomes "walk-<file stem>" with the floor's frame translation (its background
// position, (0,0) when the floor has no background) added to its waypoints, which are sorted by
// time. A file that cannot be read, names no known floor or would reuse an id gives an error
// naming the file and is left out; the building is always returned with the other walks.
ImportResult importIlcWalks(Building building, const std::vector<std::string>& walkFiles, const IlcWalkOptions& options = {});

}  // namespace libfloor
