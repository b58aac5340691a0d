// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Which coordinate reference system a GeoJSON file's positions are in, and the move of
// projected positions (UTM metres, ...) onto WGS-84 longitude/latitude with PROJ, so that every
// CRS then takes the same path to the building frame (geojson_frame.hpp).

#include "geojson_source.hpp"

#include <libfloor/import/geojson_import.hpp>

#include <nlohmann/json.hpp>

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

// Every position of every valid feature from EPSG:`epsgCode` to WGS-84 longitude/latitude. A
// position PROJ cannot transform marks its feature invalid, with an error naming it.
void transformToLonLat(std::vector<SourceFeature>& features, int epsgCode, ImportLog& log);

}  // namespace libfloor::geojson
