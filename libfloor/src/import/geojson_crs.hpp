// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Which coordinate reference system a GeoJSON file's positions are in, and the move of
// projected positions (UTM metres, ...) onto WGS-84 longitude/latitude with PROJ, so that every
// CRS then takes the same path to the building frame (geojson_frame.hpp).

#include "geojson_frame.hpp"
#include "geojson_source.hpp"

#include <libfloor/import/geojson_import.hpp>

#include <nlohmann/json.hpp>

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace libfloor::geojson {

struct ResolvedCrs {
    GeoJsonCrs kind = GeoJsonCrs::Wgs84;  // Wgs84, Local or Epsg, never FromFile
    int epsgCode = 0;                     // for Epsg
    std::string source;                   // "--crs", "the file's crs member" or "RFC 7946 default"
};

// "EPSG:32632" → 32632; also "urn:ogc:def:crs:EPSG::32632" and "urn:ogc:def:crs:EPSG:9.8:32632".
std::optional<int> epsgCodeOf(const std::string& name);

// The CRS from the options, else from the document's "crs" member (GeoJSON 2008: {"type":
// "name", "properties": {"name": ...}}), else CRS84. EPSG:4326 and CRS84 are taken as
// longitude/latitude, as GeoJSON writes them. nullopt after an error naming /crs.
std::optional<ResolvedCrs> resolveCrs(const GeoJsonImportOptions& options, const nlohmann::json& document,
                                      const std::string& fileName, ImportLog& log);

// Whether PROJ knows the code as a CRS; the error text otherwise.
std::optional<std::string> checkEpsgCode(int epsgCode);

// The building frame of a plan in EPSG:`epsgCode` metres. The plan keeps its grid axes (a
// rotation would turn the drawing's straight, axis-parallel lines into ones a hair off their
// neighbours): grid metres minus the data's south-west corner, times the ground metres per grid
// metre at the data's centre (UTM: 1/0.9996 on the central meridian). The georeference is a
// GeoOrigin at that centre, its rotation the angle from true east to grid east there (the
// meridian convergence), both measured with PROJ. Every position is checked to transform; one
// that does not marks its feature invalid, with an error naming it.
Frame projectedFrame(std::vector<SourceFeature>& features, int epsgCode,
                     const std::function<bool(const SourceFeature&)>& counts, ImportLog& log);

}  // namespace libfloor::geojson
