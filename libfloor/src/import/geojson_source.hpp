// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// GeoJSON features as read from their files, before any mapping: where each one sits (file,
// index, JSON pointer, "id"), its properties and its geometry with checked numbers.

#include <libfloor/diagnostics.hpp>

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

namespace libfloor::geojson {

// A position as written: [lon, lat] in degrees, or [x, y] in metres with GeoJsonCrs::Local.
struct Position {
    double x = 0.0;
    double y = 0.0;
    friend bool operator==(const Position&, const Position&) = default;
};

struct Ring {
    std::vector<Position> points;  // without the closing repeat and consecutive repeats
    std::string pointer;
};

struct Polygon {
    std::vector<Ring> rings;  // [0] the exterior, then the holes
    std::string pointer;
};

struct Line {
    std::vector<Position> points;  // consecutive repeats dropped
    std::string pointer;
};

struct PointGeometry {
    Position position;
    std::string pointer;
};

// Multi-geometries are flattened into their parts.
struct Geometry {
    std::string type;  // as written: "Polygon", "MultiLineString", ...; empty when there is none
    std::vector<Polygon> polygons;
    std::vector<Line> lines;
    std::vector<PointGeometry> points;
};

struct SourceFeature {
    std::string file;          // as shown in messages
    std::size_t index = 0;     // in its file's "features"
    std::string pointer;       // "/features/<index>"
    std::string id;            // its "id" member as text; empty when it has none
    std::string featureType;   // IMDF "feature_type" (or the IMDF file it came from); empty otherwise
    nlohmann::json properties = nlohmann::json::object();
    Geometry geometry;
    bool geometryValid = true;  // false when the geometry was malformed (already reported)
};

// Appends diagnostics that name the file and feature in their message.
class ImportLog {
public:
    explicit ImportLog(std::vector<Diagnostic>& diagnostics) : m_diagnostics(diagnostics) {}

    // `pointer` is absolute in the feature's file; empty: the feature itself.
    void feature(Severity severity, std::string code, const SourceFeature& feature, const std::string& pointer,
                 const std::string& message, std::string hint = {});
    void file(Severity severity, std::string code, const std::string& fileName, std::string pointer,
              const std::string& message, std::string hint = {});
    void add(Diagnostic diagnostic) { m_diagnostics.push_back(std::move(diagnostic)); }
    bool hasErrors() const;

private:
    std::vector<Diagnostic>& m_diagnostics;
};

// "feature 3 (id 'abc')" or "feature 3" when it has no id.
std::string describeFeature(const SourceFeature& feature);

// Parses one file; nullopt after an error naming the file (with line and column for bad JSON,
// and for a number literal beyond double, e.g. 1e999).
std::optional<nlohmann::json> readJsonFile(const std::string& path, const std::string& fileName, ImportLog& log);

// The one range error nlohmann's parser raises (out_of_range 406, "number overflow parsing
// '1e999'") as a "json-syntax" diagnostic of `severity`: `subject` opens the message (e.g. the
// file's name), line and column point at the literal in `text` (0 when it cannot be found).
Diagnostic numberOverflowDiagnostic(const std::string& subject, const std::string& text,
                                    const nlohmann::json::out_of_range& error, Severity severity);

// The features of a FeatureCollection, geometry parsed and checked (`wgs84`: positions must be
// longitude/latitude in range). `featureType` is given for IMDF files named after their type.
// A document that is not a FeatureCollection gives an error and no features.
std::vector<SourceFeature> readFeatures(const nlohmann::json& document, const std::string& fileName,
                                        const std::string& featureType, bool wgs84, ImportLog& log);

// A string property, or the text of an IMDF label object ({"en": "...", ...}: English, else the
// first language in key order); numbers are written out. Empty when absent or of another type.
std::string textProperty(const nlohmann::json& properties, const std::string& key);

// Whether `text` can be an element id as it is: non-empty, only [A-Za-z0-9._-].
bool isIdSafe(const std::string& text);

// Lower-case words joined by '-' ("Main Hall" → "main-hall"); `fallback` when nothing is left.
std::string slugOf(const std::string& text, const std::string& fallback);

// The options every mapped import shares (GeoJSON, DXF): positive floor height, wall thickness
// and door tolerance, a snap tolerance from 0 to 1 m; else an `invalid-option` error.
bool sharedImportOptionsUsable(double floorHeight, double wallThickness, double doorTolerance, double snapTolerance,
                               ImportLog& log);

}  // namespace libfloor::geojson
