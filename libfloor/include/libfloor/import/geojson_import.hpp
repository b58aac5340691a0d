// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Importer for indoor GeoJSON (RFC 7946): Apple's Indoor Mapping Data Format (IMDF), given as a
// folder of IMDF files or as one FeatureCollection whose features carry "feature_type", and
// plain FeatureCollections whose features name their floor in a property.
// docs/mapcompiler.md ("import geojson") describes the mapping for users.

#include <libfloor/import/ilc_import.hpp>  // ImportResult

#include <string>

namespace libfloor {

enum class GeoJsonCrs {
    FromFile,  // the file's "crs" member (GeoJSON 2008), else CRS84 as RFC 7946 says
    Wgs84,     // RFC 7946: [longitude, latitude] in degrees
    Local,     // already metres in the building frame: [x, y]
    Epsg,      // a projected CRS by its EPSG code (UTM: 326zz north, 327zz south), through PROJ
};

struct GeoJsonImportOptions {
    std::string buildingName;     // empty: the IMDF venue's name, else the file or folder name
    double floorHeight = 4.0;     // floor-to-floor; elevation = level ordinal × floorHeight
    bool makeWalls = true;        // walls along unit (room) boundaries
    WallMaterial wallMaterial = WallMaterial::Drywall;
    double wallThickness = 0.1;
    GeoJsonCrs crs = GeoJsonCrs::FromFile;
    int epsgCode = 0;             // with GeoJsonCrs::Epsg
    std::string floorProperty;    // generic GeoJSON: the property naming the floor; empty: the first of
                                  // "level", "floor", "level_id", "ordinal" that a feature has
    double doorTolerance = 0.3;   // metres an opening may lie off the wall it is placed on
    double snapTolerance = 0.02;  // m: corners closer than this become one point (0: none)
    std::string mappingFile;      // generic GeoJSON: a mapping of a property's values onto roles
                                  // (wall, door, ...; docs/mapcompiler.md); empty: none
};

// `path` is an IMDF folder (holding level.geojson, unit.geojson, ...) or one GeoJSON file (IMDF
// when its features carry "feature_type", generic otherwise).
//
// IMDF: level → Floor (id: the level's short_name, else its name, when unique among the levels
// and made of [A-Za-z0-9._-]; otherwise "level-<n>", n counting levels from 1 in file order);
// floors sorted by ordinal. The level's (Multi)Polygon → FloorPolygons "<floor>-outline-<p>"
// (Add) with holes "<floor>-outline-<p>-hole-<h>" (Remove). unit → Room "<floor>-unit-<n>" with
// walls along its rings; "opentobelow" units cut the floor (Remove polygon); elevator units at
// the same place (centroids within 1 m) on two or more levels → one Elevator "elevator-<k>";
// fixture, kiosk → non-walkable Room "<floor>-fixture-<n>" / "<floor>-kiosk-<n>"; opening →
// Door on the wall it lies on; amenity and occupant (through its anchor) → PointOfInterest. Walls are split where another
// unit's corner lies on them and identical pieces are kept once, then numbered
// "<floor>-wall-<n>".
// Generic: Polygon → Room "<floor>-room-<n>" (with "type"/"kind" "floor" or "outline": a floor
// polygon), LineString → walls, Point → PointOfInterest "<floor>-poi-<n>".
// Generic with a mapping file: by the role the mapping gives the feature's property value. Wall
// polygons → centre-line walls "<floor>-wall-<n>" as thick as the polygon; door and window
// polygons → "<floor>-door-<n>" / "<floor>-window-<n>" on the wall they lie along, or on a wall
// piece of their own size when they fill a gap between wall polygons; room, corridor and
// furniture polygons → rooms "<floor>-room-<n>", "<floor>-corridor-<n>", "<floor>-furniture-<n>"
// (furniture not walkable), making no walls; stair polygons → "stair-<n>", one flight along the
// polygon's long axis rising from the end nearer its first corner, between the mapping's floors
// (default: its own floor and the next one up); elevator polygons at one place (centroids within
// 1 m) on two or more floors → "elevator-<n>". Values the mapping does not know are reported
// (geojson-unmapped-value, one warning per value) and their features left out.
//
// Coordinates: the CRS is the option's, else the file's "crs" member, else CRS84. WGS-84
// lon/lat go onto the WGS-84 tangent plane (east, north) at the centre of the data's lon/lat
// box, then shift so that the south-west corner of all data is (0, 0); the georeference is a
// GeoOrigin at that tangent point (its building-frame position in `local`), rotation 0,
// Building::northAngleDeg 90 (x east, y north). Projected plans (EPSG codes, through PROJ) keep
// their grid axes: grid metres minus the south-west corner, times the ground scale at the
// centre; the GeoOrigin sits at the centre, rotated by the meridian convergence there.
// Local metres are taken as they are, unless the plan lies more than 10 km from the origin: then
// its south-west corner is moved to (0, 0) and an Info diagnostic gives the offset.
//
// Every diagnostic names the file, the feature (its index and "id" member) and a JSON pointer.
// The building is set only when there are no errors.
ImportResult importGeoJson(const std::string& path, const GeoJsonImportOptions& options = {});

}  // namespace libfloor
