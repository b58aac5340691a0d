// SPDX-License-Identifier: GPL-3.0-or-later
#include <libfloor/import/ilc_import.hpp>

#include "geojson_source.hpp"
#include "ilc_floor_elevation.hpp"
#include "vertex_snapping.hpp"
#include "web_mercator.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>

namespace libfloor {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using geojson::VertexSnapper;
using geojson::snapRing;
using geojson::ringDefect;

constexpr double kMinWallLength = 0.01;  // m: validation's minimum; shorter walls are dropped
constexpr double kCoveredShare = 0.5;    // an outline guessed by size must hold this share of the units

std::optional<std::string> readText(const fs::path& path) {
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) return std::nullopt;
    std::ifstream in(path, std::ios::binary);
    if (!in) return std::nullopt;
    std::string text;
    std::array<char, 1 << 16> block{};
    while (in) {
        in.read(block.data(), static_cast<std::streamsize>(block.size()));
        text.append(block.data(), static_cast<std::size_t>(in.gcount()));
    }
    if (in.bad()) return std::nullopt;
    return text;
}

// Reads a JSON file; on failure adds an error naming the file (with line and column for syntax).
std::optional<json> readJsonFile(const fs::path& path, std::vector<Diagnostic>& diagnostics, Severity severity) {
    const std::string name = path.generic_string();
    const std::optional<std::string> text = readText(path);
    if (!text) {
        diagnostics.push_back(makeDiagnostic(severity, "io", {}, {}, "cannot read '" + name + "'",
                                             "check that the file exists and is readable"));
        return std::nullopt;
    }
    try {
        return json::parse(*text);
    } catch (const json::parse_error& e) {
        Diagnostic d = makeDiagnostic(severity, "json-syntax", {}, {}, "'" + name + "' is not valid JSON: " + e.what());
        const std::size_t offset = std::min<std::size_t>(e.byte == 0 ? 0 : e.byte - 1, text->size());
        d.line = 1 + static_cast<int>(std::count(text->begin(), text->begin() + static_cast<std::ptrdiff_t>(offset), '\n'));
        const std::size_t lineStart = text->rfind('\n', offset == 0 ? 0 : offset - 1);
        d.column = static_cast<int>(offset - (lineStart == std::string::npos || offset == 0 ? 0 : lineStart + 1)) + 1;
        diagnostics.push_back(std::move(d));
        return std::nullopt;
    } catch (const json::out_of_range& e) {
        diagnostics.push_back(geojson::numberOverflowDiagnostic("'" + name + "'", *text, e, severity));
        return std::nullopt;
    }
}

std::string stringProperty(const json& properties, const char* key) {
    if (!properties.is_object()) return {};
    const auto it = properties.find(key);
    if (it == properties.end()) return {};
    if (it->is_string()) return it->get<std::string>();
    if (it->is_array()) {  // ILC categories are lists of category ids
        std::string joined;
        for (const json& item : *it) {
            if (!item.is_string()) continue;
            if (!joined.empty()) joined += ',';
            joined += item.get<std::string>();
        }
        return joined;
    }
    if (it->is_number()) return it->dump();
    return {};
}

// A GeoJSON position [lon, lat, ...]: checked, in degrees.
struct LonLat {
    double lon = 0.0;
    double lat = 0.0;
    bool operator==(const LonLat&) const = default;
};

struct FloorContext {
    std::string floorId;
    std::string fileName;
    std::vector<Diagnostic>* diagnostics = nullptr;

    void error(std::string code, std::string elementId, std::string pointer, const std::string& message) const {
        diagnostics->push_back(makeDiagnostic(Severity::Error, std::move(code), std::move(elementId), std::move(pointer),
                                              fileName + ": " + message));
    }
    void warning(std::string code, std::string elementId, std::string pointer, const std::string& message) const {
        diagnostics->push_back(makeDiagnostic(Severity::Warning, std::move(code), std::move(elementId), std::move(pointer),
                                              fileName + ": " + message));
    }
};

// A linear ring as lon/lat without the closing repeat and without consecutive repeats.
std::optional<std::vector<LonLat>> readRing(const json& ring, const std::string& pointer, const std::string& elementId,
                                            const FloorContext& ctx) {
    if (!ring.is_array()) {
        ctx.error("geojson-shape", elementId, pointer, "a ring must be an array of positions");
        return std::nullopt;
    }
    std::vector<LonLat> points;
    for (std::size_t i = 0; i < ring.size(); ++i) {
        const json& position = ring[i];
        const std::string at = pointer + "/" + std::to_string(i);
        if (!position.is_array() || position.size() < 2 || !position[0].is_number() || !position[1].is_number()) {
            ctx.error("geojson-shape", elementId, at, "a position must be an array [longitude, latitude]");
            return std::nullopt;
        }
        const LonLat p{position[0].get<double>(), position[1].get<double>()};
        if (!std::isfinite(p.lon) || !std::isfinite(p.lat) || std::abs(p.lon) > 180.0 || std::abs(p.lat) > 85.0) {
            ctx.error("geojson-coordinate", elementId, at,
                      "position (" + position[0].dump() + ", " + position[1].dump() +
                          ") is not a WGS-84 longitude/latitude inside the Web Mercator range");
            return std::nullopt;
        }
        if (!points.empty() && points.back() == p) continue;
        points.push_back(p);
    }
    if (points.size() > 1 && points.front() == points.back()) points.pop_back();
    if (points.size() < 3) {
        ctx.warning("degenerate-ring", elementId, pointer,
                    "ring has fewer than 3 distinct points and is left out");
        return std::nullopt;
    }
    return points;
}

// The rings of a Polygon (ring list) or of each polygon of a MultiPolygon.
struct GeoPolygon {
    std::string pointer;  // of its ring list
    std::vector<std::vector<LonLat>> rings;  // [0] exterior, the rest holes
};

std::vector<GeoPolygon> readPolygons(const json& geometry, const std::string& pointer, const std::string& elementId,
                                     const FloorContext& ctx) {
    std::vector<GeoPolygon> polygons;
    if (!geometry.is_object() || !geometry.contains("type") || !geometry["type"].is_string() ||
        !geometry.contains("coordinates") || !geometry["coordinates"].is_array()) {
        ctx.error("geojson-shape", elementId, pointer, "geometry needs a string 'type' and a 'coordinates' array");
        return polygons;
    }
    const std::string type = geometry["type"].get<std::string>();
    const json& coordinates = geometry["coordinates"];
    const std::string coordinatesPointer = pointer + "/coordinates";
    std::vector<std::pair<const json*, std::string>> ringLists;
    if (type == "Polygon") {
        ringLists.emplace_back(&coordinates, coordinatesPointer);
    } else if (type == "MultiPolygon") {
        for (std::size_t i = 0; i < coordinates.size(); ++i) ringLists.emplace_back(&coordinates[i], coordinatesPointer + "/" + std::to_string(i));
    } else {
        ctx.warning("geojson-unsupported-geometry", elementId, pointer + "/type",
                    "geometry type '" + type + "' is not a Polygon or MultiPolygon and is left out");
        return polygons;
    }
    for (const auto& [rings, ringsPointer] : ringLists) {
        if (!rings->is_array()) {
            ctx.error("geojson-shape", elementId, ringsPointer, "a polygon must be an array of rings");
            continue;
        }
        GeoPolygon polygon{ringsPointer, {}};
        for (std::size_t r = 0; r < rings->size(); ++r) {
            auto ring = readRing((*rings)[r], ringsPointer + "/" + std::to_string(r), elementId, ctx);
            if (!ring) {
                if (r == 0) break;  // without its exterior the holes mean nothing
                continue;
            }
            polygon.rings.push_back(std::move(*ring));
        }
        if (!polygon.rings.empty()) polygons.push_back(std::move(polygon));
    }
    return polygons;
}

std::vector<Vec2> toLocal(const std::vector<LonLat>& ring, const IlcFloorFrame& frame, Vec2 shift) {
    std::vector<Vec2> points;
    points.reserve(ring.size());
    for (const LonLat& p : ring) points.push_back(frame.toLocal(p.lon, p.lat) + shift);
    return points;
}

// "feature 3 (id 'u3')": its index in the file and, when it has one, its properties.id.
std::string describeFeature(std::size_t index, const json& properties) {
    std::string text = "feature " + std::to_string(index);
    if (const std::string id = stringProperty(properties, "id"); !id.empty()) text += " (id '" + id + "')";
    return text;
}

void addRingWalls(const std::vector<Vec2>& ring, const std::string& idPrefix, const std::string& ringPointer,
                  const std::string& feature, int& wallNumber, const IlcLayoutOptions& options, const FloorContext& ctx,
                  Floor& floor) {
    for (std::size_t i = 0; i < ring.size(); ++i) {
        const Vec2 start = ring[i];
        const Vec2 end = ring[(i + 1) % ring.size()];
        if (distance(start, end) < kMinWallLength) {
            ctx.warning("import-short-wall", idPrefix, ringPointer + "/" + std::to_string(i),
                        feature + ": edge " + std::to_string(i) + " is " + json(std::round(distance(start, end) * 1e4) / 10).dump() +
                            " mm long, under the 1 cm minimum wall length; it makes no wall");
            continue;
        }
        Wall wall;
        wall.id = idPrefix + "-wall-" + std::to_string(++wallNumber);
        wall.start = start;
        wall.end = end;
        wall.thickness = options.unitWallThickness;
        wall.material = options.unitWallMaterial;
        wall.kind = WallKind::Wall;
        floor.walls.push_back(std::move(wall));
    }
}

// Everything read from one floor folder, in that floor's own ILC frame.
struct IlcFloorSource {
    std::string id;
    fs::path directory;
    std::string geojsonName;
    json geojson;
    std::size_t outlineFeature = 0;
    IlcFloorFrame frame;
    std::optional<double> elevation;  // from the name or the outline's properties
};

// Shoelace area of a lon/lat ring, east-west degrees scaled by cos(latitude): for ranking only.
double ringArea(const std::vector<LonLat>& ring) {
    double twice = 0.0;
    for (std::size_t i = 0; i < ring.size(); ++i) {
        const LonLat& a = ring[i];
        const LonLat& b = ring[(i + 1) % ring.size()];
        twice += a.lon * b.lat - b.lon * a.lat;
    }
    return std::abs(twice) / 2.0 * std::cos(ring.front().lat * 3.14159265358979323846 / 180.0);
}

bool insideRing(const LonLat& p, const std::vector<LonLat>& ring) {
    bool inside = false;
    for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
        const LonLat& a = ring[i];
        const LonLat& b = ring[j];
        if ((a.lat > p.lat) != (b.lat > p.lat) && p.lon < (b.lon - a.lon) * (p.lat - a.lat) / (b.lat - a.lat) + a.lon) inside = !inside;
    }
    return inside;
}

// The polygons of every feature, read without reporting (the conversion reports them later).
std::vector<std::vector<GeoPolygon>> readAllPolygons(const json& features, const FloorContext& ctx) {
    std::vector<Diagnostic> ignored;
    const FloorContext quiet{ctx.floorId, ctx.fileName, &ignored};
    std::vector<std::vector<GeoPolygon>> all;
    for (std::size_t i = 0; i < features.size(); ++i) {
        const json& feature = features[i];
        if (!feature.is_object() || !feature.contains("geometry") || feature["geometry"].is_null()) {
            all.emplace_back();
            continue;
        }
        all.push_back(readPolygons(feature["geometry"], "/features/" + std::to_string(i) + "/geometry", {}, quiet));
    }
    return all;
}

const json& propertiesOf(const json& feature) {
    static const json empty = json::object();
    if (!feature.is_object()) return empty;
    const auto it = feature.find("properties");
    return it != feature.end() && it->is_object() ? *it : empty;
}

double featureArea(const std::vector<GeoPolygon>& polygons) {
    double area = 0.0;
    for (const GeoPolygon& polygon : polygons) area += ringArea(polygon.rings.front());
    return area;
}

// The outline by its role: the first feature with type or category "floor"; else, of those with
// a "floor" property (the floor's name), the largest; else the largest (Multi)Polygon that holds
// the centres of most other polygons. `how` says which rule found it.
std::optional<std::size_t> findOutline(const json& features, const std::vector<std::vector<GeoPolygon>>& polygons, std::string& how) {
    for (std::size_t i = 0; i < features.size(); ++i) {
        const json& properties = propertiesOf(features[i]);
        for (const char* key : {"type", "category"}) {
            if (stringProperty(properties, key) == "floor" && !polygons[i].empty()) {
                how = std::string("properties.") + key + " is \"floor\"";
                return i;
            }
        }
    }
    std::optional<std::size_t> best;
    for (std::size_t i = 0; i < features.size(); ++i) {
        const json& properties = propertiesOf(features[i]);
        if (!properties.contains("floor") || properties["floor"].is_null() || polygons[i].empty()) continue;
        if (!best || featureArea(polygons[i]) > featureArea(polygons[*best])) best = i;
    }
    if (best) {
        how = "it has a 'floor' property (" + propertiesOf(features[*best])["floor"].dump() + ")";
        return best;
    }
    std::vector<LonLat> centres;  // the first corner of each polygon: inside the outline when the polygon is
    for (const auto& featurePolygons : polygons) {
        for (const GeoPolygon& polygon : featurePolygons) centres.push_back(polygon.rings.front().front());
    }
    for (std::size_t i = 0; i < features.size(); ++i) {
        if (polygons[i].empty()) continue;
        if (best && featureArea(polygons[i]) <= featureArea(polygons[*best])) continue;
        std::size_t others = 0;
        std::size_t held = 0;
        for (std::size_t k = 0; k < polygons.size(); ++k) {
            if (k == i) continue;
            for (const GeoPolygon& polygon : polygons[k]) {
                ++others;
                const LonLat& corner = polygon.rings.front().front();
                const bool inside = std::any_of(polygons[i].begin(), polygons[i].end(), [&](const GeoPolygon& outer) {
                    return insideRing(corner, outer.rings.front()) ||
                           std::find(outer.rings.front().begin(), outer.rings.front().end(), corner) != outer.rings.front().end();
                });
                if (inside) ++held;
            }
        }
        if (others > 0 && static_cast<double>(held) >= kCoveredShare * static_cast<double>(others)) best = i;
    }
    if (best) how = "it is the largest (Multi)Polygon and holds most of the other features";
    return best;
}

// Finds the outline and its frame; false (with an error) when there is no usable outline.
bool readOutlineFrame(IlcFloorSource& source, const FloorContext& ctx) {
    const json& features = source.geojson["features"];
    std::string how;
    const std::optional<std::size_t> outline = findOutline(features, readAllPolygons(features, ctx), how);
    if (!outline) {
        ctx.error("ilc-no-outline", source.id, "/features",
                  "no feature is the floor outline: none has properties.type or properties.category \"floor\" or a "
                  "'floor' property, and no (Multi)Polygon holds most of the other features");
        return false;
    }
    if (*outline != 0) {
        ctx.warning("ilc-outline-not-first", source.id, "/features/" + std::to_string(*outline),
                    "the floor outline is feature " + std::to_string(*outline) + " (" + how +
                        "), not feature 0; its extent sets the frame");
    }
    source.outlineFeature = *outline;
    const std::string pointer = "/features/" + std::to_string(*outline) + "/geometry";
    const json& feature = features[*outline];
    const std::vector<GeoPolygon> polygons =
        readPolygons(feature.contains("geometry") ? feature["geometry"] : json(), pointer, source.id, ctx);
    double minLon = std::numeric_limits<double>::infinity();
    double minLat = std::numeric_limits<double>::infinity();
    double latSum = 0.0;
    std::size_t count = 0;
    for (const GeoPolygon& polygon : polygons) {
        for (const auto& ring : polygon.rings) {
            for (const LonLat& p : ring) {
                minLon = std::min(minLon, p.lon);
                minLat = std::min(minLat, p.lat);
                latSum += p.lat;
                ++count;
            }
        }
    }
    if (count == 0) {
        ctx.error("ilc-no-outline", source.id, pointer, "the floor outline has no usable polygon");
        return false;
    }
    source.frame = {minLon, minLat, latSum / static_cast<double>(count)};
    return true;
}

Vec2 outlineExtent(const IlcFloorSource& source, const FloorContext& ctx) {
    const json& feature = source.geojson["features"][source.outlineFeature];
    std::vector<Diagnostic> ignored;  // already reported by readOutlineFrame
    const FloorContext quiet{ctx.floorId, ctx.fileName, &ignored};
    Vec2 extent;
    for (const GeoPolygon& polygon :
         readPolygons(feature["geometry"], "/features/" + std::to_string(source.outlineFeature) + "/geometry", source.id, quiet)) {
        for (const Vec2& p : toLocal(polygon.rings.front(), source.frame, {})) extent = {std::max(extent.x, p.x), std::max(extent.y, p.y)};
    }
    return extent;
}

// The first non-empty of the name properties the survey exports use.
std::string nameOf(const json& properties) {
    for (const char* key : {"name", "display", "title", "label"}) {
        if (std::string name = stringProperty(properties, key); !name.empty()) return name;
    }
    return {};
}

// The ring in the building frame with near-coincident corners snapped; nullopt, after a warning
// naming the feature, when nothing usable is left of it.
std::optional<std::vector<Vec2>> planRing(const std::vector<LonLat>& ring, const IlcFloorSource& source, Vec2 shift,
                                          VertexSnapper& snapper, const std::string& elementId, const std::string& pointer,
                                          const std::string& feature, const FloorContext& ctx) {
    std::vector<Vec2> points = snapRing(toLocal(ring, source.frame, shift), snapper);
    if (const std::optional<std::string> defect = ringDefect(points)) {
        ctx.warning("import-degenerate-ring", elementId, pointer,
                    feature + ": ring is left out: after snapping corners closer than " + json(snapper.tolerance()).dump() +
                        " m, " + *defect);
        return std::nullopt;
    }
    return points;
}

void convertFloor(const IlcFloorSource& source, Vec2 shift, const IlcLayoutOptions& options, const FloorContext& ctx, Floor& floor) {
    const json& features = source.geojson["features"];
    for (std::size_t i = 0; i < features.size(); ++i) {
        const json& feature = features[i];
        const std::string pointer = "/features/" + std::to_string(i);
        const bool isOutline = i == source.outlineFeature;
        const std::string baseId = isOutline ? floor.id + "-outline" : floor.id + "-unit-" + std::to_string(i);
        if (!feature.is_object() || !feature.contains("geometry") || feature["geometry"].is_null()) {
            ctx.warning("geojson-shape", baseId, pointer, "feature has no geometry and is left out");
            continue;
        }
        const json& properties = propertiesOf(feature);
        const std::string described = describeFeature(i, properties);
        const std::vector<GeoPolygon> polygons = readPolygons(feature["geometry"], pointer + "/geometry", baseId, ctx);
        // Each polygon's rings in the plan, [0] the exterior; polygons whose exterior is unusable are left out.
        std::vector<std::vector<std::vector<Vec2>>> planned;
        std::vector<const GeoPolygon*> plannedSource;
        for (std::size_t p = 0; p < polygons.size(); ++p) {
            const std::string partId = isOutline || polygons.size() == 1 ? baseId : baseId + "-part-" + std::to_string(p + 1);
            std::vector<std::vector<Vec2>> rings;
            for (std::size_t r = 0; r < polygons[p].rings.size(); ++r) {
                // Within each ring only: every unit is walled on its own (no shared walls to
                // merge), and the real site 1 keeps its corners as surveyed.
                VertexSnapper snapper(options.snapTolerance);
                std::optional<std::vector<Vec2>> ring = planRing(polygons[p].rings[r], source, shift, snapper, partId,
                                                                 polygons[p].pointer + "/" + std::to_string(r), described, ctx);
                if (!ring) {
                    if (r == 0) break;  // without its exterior the holes mean nothing
                    continue;
                }
                rings.push_back(std::move(*ring));
            }
            if (rings.empty()) continue;
            planned.push_back(std::move(rings));
            plannedSource.push_back(&polygons[p]);
        }
        if (isOutline) {
            for (std::size_t p = 0; p < planned.size(); ++p) {
                const std::string outlineId = baseId + "-" + std::to_string(p + 1);
                for (std::size_t r = 0; r < planned[p].size(); ++r) {
                    FloorPolygon polygon;
                    polygon.id = r == 0 ? outlineId : outlineId + "-hole-" + std::to_string(r);
                    polygon.name = nameOf(properties);
                    polygon.role = r == 0 ? PolygonRole::Add : PolygonRole::Remove;
                    polygon.points = std::move(planned[p][r]);
                    floor.polygons.push_back(std::move(polygon));
                }
            }
            continue;
        }
        for (std::size_t p = 0; p < planned.size(); ++p) {
            const std::size_t part = static_cast<std::size_t>(plannedSource[p] - polygons.data());
            const std::string roomId = polygons.size() == 1 ? baseId : baseId + "-part-" + std::to_string(part + 1);
            Room room;
            room.id = roomId;
            room.name = nameOf(properties);
            room.category = stringProperty(properties, "category");
            room.walkable = options.unitsWalkable;
            room.points = planned[p].front();
            int wallNumber = 0;
            for (std::size_t r = 0; r < planned[p].size(); ++r) {
                addRingWalls(planned[p][r], roomId, plannedSource[p]->pointer + "/" + std::to_string(r), described, wallNumber,
                             options, ctx, floor);
            }
            if (planned[p].size() > 1) {
                ctx.warning("ilc-unit-hole", roomId, plannedSource[p]->pointer,
                            "unit has " + std::to_string(planned[p].size() - 1) +
                                " hole(s): their walls are imported, the room keeps its outer ring only");
            }
            floor.rooms.push_back(std::move(room));
        }
    }
}

std::string slug(const std::string& name) {
    std::string out;
    for (const char c : name) {
        const bool alnum = (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9');
        if (alnum) out += c;
        else if (c >= 'A' && c <= 'Z') out += static_cast<char>(c - 'A' + 'a');
        else if (!out.empty() && out.back() != '-') out += '-';
    }
    while (!out.empty() && out.back() == '-') out.pop_back();
    return out.empty() ? "building" : out;
}

std::string backgroundPath(const fs::path& image, const std::string& outputDirectory) {
    if (outputDirectory.empty()) return image.generic_string();
    std::error_code ec;
    const fs::path from = fs::weakly_canonical(fs::absolute(outputDirectory, ec), ec);
    const fs::path to = fs::weakly_canonical(fs::absolute(image, ec), ec);
    const fs::path relative = to.lexically_relative(from);
    return relative.empty() ? image.generic_string() : relative.generic_string();
}

}  // namespace

ImportResult importIlcLayout(const std::vector<std::string>& floorDirectories, const IlcLayoutOptions& options) {
    ImportResult result;
    std::vector<Diagnostic>& diagnostics = result.diagnostics;
    if (floorDirectories.empty()) {
        diagnostics.push_back(makeDiagnostic(Severity::Error, "ilc-no-floors", {}, {}, "no ILC floor folders were given",
                                             "pass the folders B1, F1, F2, ... of one site"));
        return result;
    }
    if (!(options.floorHeight > 0.0) || !std::isfinite(options.floorHeight) || !(options.unitWallThickness > 0.0) ||
        !(options.snapTolerance >= 0.0) || !(options.snapTolerance <= 1.0)) {
        diagnostics.push_back(makeDiagnostic(Severity::Error, "invalid-option", {}, {},
                                             "the floor height and the unit wall thickness must be positive, the snap tolerance from 0 to 1 m"));
        return result;
    }

    std::vector<IlcFloorSource> sources;
    std::set<std::string> seenIds;
    for (const std::string& directoryName : floorDirectories) {
        IlcFloorSource source;
        source.directory = fs::path(directoryName).lexically_normal();
        if (!source.directory.has_filename()) source.directory = source.directory.parent_path();
        source.id = source.directory.filename().string();
        source.geojsonName = (source.directory / "geojson_map.json").generic_string();
        std::error_code ec;
        if (!fs::is_directory(source.directory, ec)) {
            diagnostics.push_back(makeDiagnostic(Severity::Error, "io", source.id, {},
                                                 "floor folder '" + source.directory.generic_string() + "' does not exist"));
            continue;
        }
        if (!seenIds.insert(source.id).second) {
            diagnostics.push_back(makeDiagnostic(Severity::Error, "duplicate-id", source.id, {},
                                                 "two floor folders are named '" + source.id + "' ('" +
                                                     source.directory.generic_string() + "')",
                                                 "each floor folder of a site needs its own name"));
            continue;
        }
        const FloorContext ctx{source.id, source.geojsonName, &diagnostics};
        std::optional<json> geojson = readJsonFile(source.directory / "geojson_map.json", diagnostics, Severity::Error);
        if (!geojson) continue;
        if (!geojson->is_object() || !geojson->contains("features") || !(*geojson)["features"].is_array()) {
            ctx.error("geojson-shape", source.id, "/features", "a GeoJSON FeatureCollection with a 'features' array is needed");
            continue;
        }
        source.geojson = std::move(*geojson);
        if (!readOutlineFrame(source, ctx)) continue;
        source.elevation = ilcFloorElevation(source.id, options.floorHeight);
        if (!source.elevation) {
            const json& outlineProperties = propertiesOf(source.geojson["features"][source.outlineFeature]);
            if (const std::optional<FloorElevationSource> fromProperty = ilcFloorElevationFromProperties(outlineProperties, options.floorHeight)) {
                source.elevation = fromProperty->elevation;
                diagnostics.push_back(makeDiagnostic(
                    Severity::Info, "ilc-floor-elevation-property", source.id,
                    "/features/" + std::to_string(source.outlineFeature) + "/properties/" + fromProperty->property,
                    source.geojsonName + ": floor folder '" + source.id + "' is not a floor name; its outline's " +
                        fromProperty->property + " " + outlineProperties[fromProperty->property].dump() + " places it at elevation " +
                        json(fromProperty->elevation).dump() + " m"));
            }
        }
        sources.push_back(std::move(source));
    }
    if (hasErrors(diagnostics)) return result;

    // Floors with other names go above the named ones, in the order given.
    double top = -std::numeric_limits<double>::infinity();
    for (const IlcFloorSource& source : sources) {
        if (source.elevation) top = std::max(top, *source.elevation);
    }
    if (!std::isfinite(top)) top = -options.floorHeight;
    for (IlcFloorSource& source : sources) {
        if (source.elevation) continue;
        top += options.floorHeight;
        source.elevation = top;
        diagnostics.push_back(makeDiagnostic(Severity::Warning, "ilc-floor-name", source.id, {},
                                             "floor folder '" + source.id + "' is not a floor name (B<k>, F<k>, <k>F, L<k>, G) and its outline names no floor; placed at elevation " +
                                                 json(top).dump() + " m by its order",
                                             "rename it (F1 is the ground floor) or fix the elevation in the editor"));
    }
    std::stable_sort(sources.begin(), sources.end(),
                     [](const IlcFloorSource& a, const IlcFloorSource& b) { return *a.elevation < *b.elevation; });
    for (std::size_t i = 1; i < sources.size(); ++i) {
        if (*sources[i].elevation == *sources[i - 1].elevation) {
            diagnostics.push_back(makeDiagnostic(Severity::Warning, "ilc-floor-elevation", sources[i].id, {},
                                                 "floors '" + sources[i - 1].id + "' and '" + sources[i].id +
                                                     "' get the same elevation"));
        }
    }

    const auto reference = std::find_if(sources.begin(), sources.end(), [](const IlcFloorSource& s) { return s.id == "F1" || s.id == "f1"; });
    const IlcFloorFrame& referenceFrame = reference != sources.end() ? reference->frame : sources.front().frame;
    const Vec2 referenceOrigin = webMercator(referenceFrame.originLongitude, referenceFrame.originLatitude);
    const double referenceScale = referenceFrame.scale();

    Building building;
    const fs::path parent = fs::absolute(sources.front().directory).lexically_normal().parent_path();
    building.name = !options.buildingName.empty() ? options.buildingName : parent.filename().string();
    building.id = slug(building.name);
    building.northAngleDeg = 90.0;  // x east, y north
    building.georeference.origin = GeoOrigin{.latitude = referenceFrame.originLatitude,
                                             .longitude = referenceFrame.originLongitude,
                                             .altitude = 0.0,
                                             .local = {},
                                             .rotationDeg = 0.0};

    for (const IlcFloorSource& source : sources) {
        const FloorContext ctx{source.id, source.geojsonName, &diagnostics};
        const Vec2 shift = (webMercator(source.frame.originLongitude, source.frame.originLatitude) - referenceOrigin) * referenceScale;
        Floor floor;
        floor.id = source.id;
        floor.name = source.id;
        floor.elevation = *source.elevation;
        floor.height = options.floorHeight;
        convertFloor(source, shift, options, ctx, floor);

        FloorBackground background;
        const fs::path image = source.directory / "floor_image.png";
        background.path = backgroundPath(image, options.outputDirectory);
        background.position = shift;
        std::error_code ec;
        if (!fs::is_regular_file(image, ec)) {
            diagnostics.push_back(makeDiagnostic(Severity::Warning, "ilc-missing-image", floor.id, {},
                                                 "'" + image.generic_string() + "' is missing; the background still records the floor's frame"));
        }
        std::vector<Diagnostic> infoDiagnostics;
        const fs::path infoPath = source.directory / "floor_info.json";
        const std::optional<json> info = readJsonFile(infoPath, infoDiagnostics, Severity::Warning);
        const json* mapInfo = info && info->is_object() && info->contains("map_info") ? &(*info)["map_info"] : nullptr;
        if (mapInfo && mapInfo->is_object() && mapInfo->contains("width") && mapInfo->contains("height") &&
            (*mapInfo)["width"].is_number() && (*mapInfo)["height"].is_number() && (*mapInfo)["width"].get<double>() > 0.0 &&
            (*mapInfo)["height"].get<double>() > 0.0) {
            background.width = (*mapInfo)["width"].get<double>();
            background.height = (*mapInfo)["height"].get<double>();
        } else {
            const Vec2 extent = outlineExtent(source, ctx);
            background.width = extent.x;
            background.height = extent.y;
            if (infoDiagnostics.empty()) {
                infoDiagnostics.push_back(makeDiagnostic(Severity::Warning, "ilc-floor-info", floor.id, "/map_info",
                                                         "'" + infoPath.generic_string() + "' has no positive map_info.width and map_info.height"));
            }
            for (Diagnostic& d : infoDiagnostics) {
                d.elementId = floor.id;
                d.message += "; the background takes the outline's extent";
                diagnostics.push_back(std::move(d));
            }
        }
        floor.background = std::move(background);
        building.floors.push_back(std::move(floor));
    }
    if (!hasErrors(diagnostics)) result.building = std::move(building);
    return result;
}

}  // namespace libfloor
