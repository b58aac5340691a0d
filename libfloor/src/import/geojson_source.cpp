// SPDX-License-Identifier: GPL-3.0-or-later
#include "geojson_source.hpp"

#include <libfloor/io/atomic_file.hpp>

#include <algorithm>
#include <cmath>

namespace libfloor::geojson {

namespace {

using nlohmann::json;

constexpr double kMaxLocal = 1e8;  // m: projected or local coordinates past this are no place on Earth
constexpr const char* kLocalCrsHint = "if the coordinates are metres, import with the local CRS (--crs local)";

std::string indexed(const std::string& pointer, std::size_t i) { return pointer + "/" + std::to_string(i); }

// Parses the geometry of one feature; reports problems against it. Reads into `out`.
class GeometryReader {
public:
    GeometryReader(SourceFeature& feature, bool wgs84, ImportLog& log) : m_feature(feature), m_wgs84(wgs84), m_log(log) {}

    void read(const json& geometry, const std::string& pointer) {
        if (geometry.is_null()) return;
        if (!geometry.is_object() || !geometry.contains("type") || !geometry["type"].is_string()) {
            fail(pointer, "geometry must be null or an object with a string 'type'");
            return;
        }
        Geometry& out = m_feature.geometry;
        out.type = geometry["type"].get<std::string>();
        static const std::vector<std::string> known{"Point", "MultiPoint", "LineString", "MultiLineString", "Polygon", "MultiPolygon"};
        if (std::find(known.begin(), known.end(), out.type) == known.end()) {
            m_log.feature(Severity::Warning, "geojson-unsupported-geometry", m_feature, pointer + "/type",
                          "geometry type '" + out.type + "' is not imported; the feature is left out");
            out.type.clear();
            return;
        }
        const std::string at = pointer + "/coordinates";
        if (!geometry.contains("coordinates") || !geometry["coordinates"].is_array()) {
            fail(at, out.type + " geometry needs a 'coordinates' array");
            return;
        }
        const json& c = geometry["coordinates"];
        if (out.type == "Point") readPoint(c, at);
        if (out.type == "MultiPoint") {
            for (std::size_t i = 0; i < c.size(); ++i) readPoint(c[i], indexed(at, i));
        }
        if (out.type == "LineString") readLine(c, at);
        if (out.type == "MultiLineString") {
            for (std::size_t i = 0; i < c.size(); ++i) {
                if (nested(c[i], indexed(at, i), "a MultiLineString's coordinates must be an array of LineStrings (arrays of positions)")) {
                    readLine(c[i], indexed(at, i));
                }
            }
        }
        if (out.type == "Polygon") readPolygon(c, at);
        if (out.type == "MultiPolygon") {
            for (std::size_t i = 0; i < c.size(); ++i) {
                if (nested(c[i], indexed(at, i), "a MultiPolygon's coordinates must be an array of Polygons (arrays of rings)")) {
                    readPolygon(c[i], indexed(at, i));
                }
            }
        }
    }

private:
    void fail(const std::string& pointer, const std::string& message, std::string hint = {}) {
        m_feature.geometryValid = false;
        m_log.feature(Severity::Error, "geojson-geometry", m_feature, pointer, message, std::move(hint));
    }

    // True when `value` is an array whose items are arrays (one nesting level more to come).
    bool nested(const json& value, const std::string& pointer, const std::string& message) {
        if (value.is_array() && std::all_of(value.begin(), value.end(), [](const json& v) { return v.is_array(); })) return true;
        fail(pointer, message);
        return false;
    }

    std::optional<Position> readPosition(const json& value, const std::string& pointer) {
        if (!value.is_array() || value.size() < 2) {
            fail(pointer, "a position must be an array of two or three numbers");
            return std::nullopt;
        }
        for (std::size_t i = 0; i < 2; ++i) {
            if (!value[i].is_number() || !std::isfinite(value[i].get<double>())) {
                fail(indexed(pointer, i), "coordinate " + value[i].dump() + " is not a finite number");
                return std::nullopt;
            }
        }
        const Position p{value[0].get<double>(), value[1].get<double>()};
        if (m_wgs84 && (std::abs(p.x) > 180.0 || std::abs(p.y) > 90.0)) {
            fail(pointer, "position [" + value[0].dump() + ", " + value[1].dump() + "] is not a WGS-84 longitude/latitude",
                 kLocalCrsHint);
            return std::nullopt;
        }
        if (!m_wgs84 && (std::abs(p.x) > kMaxLocal || std::abs(p.y) > kMaxLocal)) {
            fail(pointer, "position [" + value[0].dump() + ", " + value[1].dump() + "] is more than 100 000 km from the origin");
            return std::nullopt;
        }
        return p;
    }

    std::optional<std::vector<Position>> readPositions(const json& value, const std::string& pointer) {
        std::vector<Position> points;
        for (std::size_t i = 0; i < value.size(); ++i) {
            const std::optional<Position> p = readPosition(value[i], indexed(pointer, i));
            if (!p) return std::nullopt;
            if (points.empty() || !(points.back() == *p)) points.push_back(*p);
        }
        return points;
    }

    void readPoint(const json& value, const std::string& pointer) {
        if (const std::optional<Position> p = readPosition(value, pointer)) m_feature.geometry.points.push_back({*p, pointer});
    }

    void readLine(const json& value, const std::string& pointer) {
        if (!nested(value, pointer, "a LineString's coordinates must be an array of positions")) return;
        std::optional<std::vector<Position>> points = readPositions(value, pointer);
        if (!points) return;
        if (points->size() < 2) {
            fail(pointer, "a LineString needs at least two distinct positions, not " + std::to_string(points->size()));
            return;
        }
        m_feature.geometry.lines.push_back({std::move(*points), pointer});
    }

    void readPolygon(const json& value, const std::string& pointer) {
        if (!nested(value, pointer, "a Polygon's coordinates must be an array of rings (arrays of positions)")) return;
        if (value.empty()) {
            fail(pointer, "a Polygon needs at least its exterior ring");
            return;
        }
        Polygon polygon{{}, pointer};
        for (std::size_t r = 0; r < value.size(); ++r) {
            const std::string at = indexed(pointer, r);
            if (!nested(value[r], at, "a ring must be an array of positions ([x, y] arrays); is the Polygon nested one level too shallow?")) {
                return;
            }
            std::optional<std::vector<Position>> points = readPositions(value[r], at);
            if (!points) return;
            if (points->size() > 1 && points->front() == points->back()) {
                points->pop_back();
            } else if (points->size() >= 3) {
                m_log.feature(Severity::Warning, "geojson-unclosed-ring", m_feature, at,
                              "ring is not closed (RFC 7946 rings end with their first position); it is closed here");
            }
            if (points->size() < 3) {
                fail(at, "ring has " + std::to_string(points->size()) + " distinct positions; a ring needs at least 3");
                return;
            }
            polygon.rings.push_back({std::move(*points), at});
        }
        m_feature.geometry.polygons.push_back(std::move(polygon));
    }

    SourceFeature& m_feature;
    bool m_wgs84;
    ImportLog& m_log;
};

}  // namespace

void ImportLog::feature(Severity severity, std::string code, const SourceFeature& f, const std::string& pointer,
                        const std::string& message, std::string hint) {
    m_diagnostics.push_back(makeDiagnostic(severity, std::move(code), f.id, pointer.empty() ? f.pointer : pointer,
                                           f.file + ": " + describeFeature(f) + ": " + message, std::move(hint)));
}

void ImportLog::file(Severity severity, std::string code, const std::string& fileName, std::string pointer,
                     const std::string& message, std::string hint) {
    m_diagnostics.push_back(makeDiagnostic(severity, std::move(code), {}, std::move(pointer), fileName + ": " + message, std::move(hint)));
}

bool ImportLog::hasErrors() const { return libfloor::hasErrors(m_diagnostics); }

std::string describeFeature(const SourceFeature& feature) {
    std::string text = "feature " + std::to_string(feature.index);
    if (!feature.featureType.empty()) text = feature.featureType + " " + text;
    if (!feature.id.empty()) text += " (id '" + feature.id + "')";
    return text;
}

std::optional<json> readJsonFile(const std::string& path, const std::string& fileName, ImportLog& log) {
    std::string error;
    const std::optional<std::string> text = readFile(path, &error);
    if (!text) {
        log.file(Severity::Error, "io", fileName, {}, "cannot be read" + (error.empty() ? "" : ": " + error),
                 "check that the file exists and is readable");
        return std::nullopt;
    }
    try {
        return json::parse(*text);
    } catch (const json::parse_error& e) {
        Diagnostic d = makeDiagnostic(Severity::Error, "json-syntax", {}, {}, fileName + ": not valid JSON: " + e.what(), {});
        const std::size_t offset = std::min<std::size_t>(e.byte == 0 ? 0 : e.byte - 1, text->size());
        d.line = 1 + static_cast<int>(std::count(text->begin(), text->begin() + static_cast<std::ptrdiff_t>(offset), '\n'));
        const std::size_t lineStart = offset == 0 ? std::string::npos : text->rfind('\n', offset - 1);
        d.column = static_cast<int>(offset - (lineStart == std::string::npos ? 0 : lineStart + 1)) + 1;
        log.add(std::move(d));
        return std::nullopt;
    } catch (const json::out_of_range& e) {
        log.add(numberOverflowDiagnostic(fileName, *text, e, Severity::Error));
        return std::nullopt;
    }
}

Diagnostic numberOverflowDiagnostic(const std::string& subject, const std::string& text, const json::out_of_range& error,
                                    Severity severity) {
    Diagnostic d = makeDiagnostic(severity, "json-syntax", {}, {},
                                  subject + ": holds a number too large for a double: " + error.what(),
                                  "write a finite number (at most about 1.8e308)");
    // The message quotes the literal: find it in the text for line and column.
    const std::string_view what = error.what();
    const std::size_t open = what.find('\'');
    const std::size_t close = open == std::string_view::npos ? std::string_view::npos : what.find('\'', open + 1);
    if (close != std::string_view::npos && close > open + 1) {
        const std::size_t offset = text.find(what.substr(open + 1, close - open - 1));
        if (offset != std::string::npos) {
            d.line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(offset), '\n'));
            const std::size_t lineStart = offset == 0 ? std::string::npos : text.rfind('\n', offset - 1);
            d.column = static_cast<int>(offset - (lineStart == std::string::npos ? 0 : lineStart + 1)) + 1;
        }
    }
    return d;
}

std::vector<SourceFeature> readFeatures(const json& document, const std::string& fileName, const std::string& featureType,
                                        bool wgs84, ImportLog& log) {
    std::vector<SourceFeature> features;
    if (!document.is_object() || !document.contains("features") || !document["features"].is_array()) {
        log.file(Severity::Error, "geojson-shape", fileName, "/features",
                 "a GeoJSON FeatureCollection with a 'features' array is needed");
        return features;
    }
    const json& list = document["features"];
    for (std::size_t i = 0; i < list.size(); ++i) {
        const json& item = list[i];
        SourceFeature feature;
        feature.file = fileName;
        feature.index = i;
        feature.pointer = "/features/" + std::to_string(i);
        feature.featureType = featureType;
        if (!item.is_object()) {
            log.feature(Severity::Error, "geojson-shape", feature, {}, "a feature must be a JSON object, not " + std::string(item.type_name()));
            continue;
        }
        if (const auto id = item.find("id"); id != item.end()) {
            if (id->is_string()) feature.id = id->get<std::string>();
            else if (id->is_number()) feature.id = id->dump();
        }
        if (const auto type = item.find("feature_type"); type != item.end() && type->is_string()) {
            const std::string own = type->get<std::string>();
            if (featureType.empty()) {
                feature.featureType = own;
            } else if (own != featureType) {
                log.feature(Severity::Warning, "imdf-feature-type", feature, feature.pointer + "/feature_type",
                            "says feature_type '" + own + "' but is in the " + featureType + " file; read as a " + featureType);
            }
        }
        if (const auto properties = item.find("properties"); properties != item.end() && !properties->is_null()) {
            if (properties->is_object()) {
                feature.properties = *properties;
            } else {
                log.feature(Severity::Warning, "geojson-shape", feature, feature.pointer + "/properties",
                            "'properties' must be an object or null; it is ignored");
            }
        }
        if (item.contains("geometry")) GeometryReader(feature, wgs84, log).read(item["geometry"], feature.pointer + "/geometry");
        features.push_back(std::move(feature));
    }
    return features;
}

std::string textProperty(const json& properties, const std::string& key) {
    if (!properties.is_object()) return {};
    const auto it = properties.find(key);
    if (it == properties.end()) return {};
    if (it->is_string()) return it->get<std::string>();
    if (it->is_number()) return it->dump();
    if (it->is_object()) {  // IMDF labels: language tag → text
        if (const auto en = it->find("en"); en != it->end() && en->is_string()) return en->get<std::string>();
        for (const auto& [language, text] : it->items()) {
            if (text.is_string()) return text.get<std::string>();
        }
    }
    return {};
}

bool isIdSafe(const std::string& text) {
    return !text.empty() && std::all_of(text.begin(), text.end(), [](char c) {
        return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' || c == '_' || c == '-';
    });
}

std::string slugOf(const std::string& text, const std::string& fallback) {
    std::string out;
    for (const char c : text) {
        if ((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9')) out += c;
        else if (c >= 'A' && c <= 'Z') out += static_cast<char>(c - 'A' + 'a');
        else if (!out.empty() && out.back() != '-') out += '-';
    }
    while (!out.empty() && out.back() == '-') out.pop_back();
    return out.empty() ? fallback : out;
}

bool sharedImportOptionsUsable(double floorHeight, double wallThickness, double doorTolerance, double snapTolerance,
                               ImportLog& log) {
    const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
    const bool snapUsable = snapTolerance >= 0.0 && snapTolerance <= 1.0;
    if (positive(floorHeight) && positive(wallThickness) && positive(doorTolerance) && snapUsable) return true;
    log.file(Severity::Error, "invalid-option", "options", {},
             "the floor height, the wall thickness and the door tolerance must be positive numbers, the snap tolerance "
             "from 0 to 1 m");
    return false;
}

}  // namespace libfloor::geojson
