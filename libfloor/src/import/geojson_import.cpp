// SPDX-License-Identifier: GPL-3.0-or-later
#include <libfloor/import/geojson_import.hpp>

#include "feature_mapping.hpp"
#include "geojson_crs.hpp"
#include "geojson_mapping.hpp"

#include <cmath>
#include <filesystem>
#include <set>

namespace libfloor {

namespace {

namespace fs = std::filesystem;
using namespace geojson;

// The IMDF files of an IMDF folder, in the order they are read. The mapping looks features up
// by their type, so this order only fixes the order of diagnostics.
const std::vector<std::string> kImdfFiles{"venue",   "footprint", "building", "level",    "section",  "unit",
                                          "fixture", "opening",   "amenity",  "anchor",   "occupant", "kiosk",
                                          "detail",  "geofence",  "address",  "relationship"};

// Features that place the building: the frame and its south-west corner come from these only
// (a venue or footprint polygon may reach far past the building, over car parks).
bool placesBuilding(const SourceFeature& f, bool imdf) {
    if (!imdf) return true;
    static const std::set<std::string> placing{"level", "unit", "fixture", "kiosk", "opening", "amenity", "anchor"};
    return placing.contains(f.featureType);
}

std::string buildingNameOf(const std::vector<SourceFeature>& features, const fs::path& path) {
    for (const SourceFeature& f : features) {
        if (f.featureType != "venue") continue;
        if (std::string name = textProperty(f.properties, "name"); !name.empty()) return name;
    }
    fs::path named = fs::absolute(path).lexically_normal();
    if (!named.has_filename()) named = named.parent_path();
    std::string name = named.filename().string();
    for (const std::string suffix : {".geojson", ".json"}) {
        if (name.size() > suffix.size() && name.ends_with(suffix)) {
            name.resize(name.size() - suffix.size());
            break;
        }
    }
    return name;
}

bool optionsUsable(const GeoJsonImportOptions& options, ImportLog& log) {
    return sharedImportOptionsUsable(options.floorHeight, options.wallThickness, options.doorTolerance, options.snapTolerance, log);
}

}  // namespace

ImportResult importGeoJson(const std::string& path, const GeoJsonImportOptions& options) {
    ImportResult result;
    ImportLog log(result.diagnostics);
    if (!optionsUsable(options, log)) return result;
    const fs::path input(path);
    std::error_code ec;
    std::vector<SourceFeature> features;
    bool imdf = false;
    std::optional<ResolvedCrs> crs;
    if (fs::is_directory(input, ec)) {
        imdf = true;
        if (!fs::is_regular_file(input / "level.geojson", ec)) {
            log.file(Severity::Error, "imdf-no-levels", input.generic_string(), {},
                     "this folder holds no level.geojson, so it is not an IMDF folder",
                     "pass the folder holding the IMDF files, or a single GeoJSON file");
            return result;
        }
        // IMDF is WGS-84 by its specification; only --crs overrides that.
        crs = resolveCrs(options, nlohmann::json::object(), input.generic_string(), log);
        bool allRead = true;
        for (const std::string& type : kImdfFiles) {
            const fs::path file = input / (type + ".geojson");
            if (!fs::is_regular_file(file, ec)) continue;
            const std::string fileName = file.generic_string();
            const std::optional<nlohmann::json> document = readJsonFile(file.string(), fileName, log);
            if (!document) {
                allRead = false;
                continue;
            }
            std::vector<SourceFeature> read = readFeatures(*document, fileName, type, crs->kind == GeoJsonCrs::Wgs84, log);
            features.insert(features.end(), std::make_move_iterator(read.begin()), std::make_move_iterator(read.end()));
        }
        // Mapping what could be read would bury the real problem under warnings about missing levels.
        if (!allRead) return result;
    } else if (fs::is_regular_file(input, ec)) {
        const std::string fileName = input.generic_string();
        const std::optional<nlohmann::json> document = readJsonFile(path, fileName, log);
        if (!document) return result;
        crs = resolveCrs(options, *document, fileName, log);
        if (!crs) return result;
        features = readFeatures(*document, fileName, {}, crs->kind == GeoJsonCrs::Wgs84, log);
        imdf = std::any_of(features.begin(), features.end(), [](const SourceFeature& f) { return !f.featureType.empty(); });
    } else {
        log.file(Severity::Error, "io", input.generic_string(), {}, "does not exist (neither a file nor a folder)");
        return result;
    }
    if (crs->kind == GeoJsonCrs::Epsg) {
        if (const std::optional<std::string> problem = checkEpsgCode(crs->epsgCode)) {
            log.file(Severity::Error, "geojson-crs", input.generic_string(), "/crs", "EPSG:" + std::to_string(crs->epsgCode) +
                     " (" + crs->source + "): " + *problem, "give the plan's CRS with --crs EPSG:<code>");
            return result;
        }
    }
    // Features with malformed geometry are reported and skipped; the mapping still runs, so that
    // every problem (a ring crossing itself, too) is listed at once. No building comes back.
    const auto counts = [imdf](const SourceFeature& f) { return placesBuilding(f, imdf); };
    const Frame frame = crs->kind == GeoJsonCrs::Epsg ? projectedFrame(features, crs->epsgCode, counts, log)
                                                      : makeFrame(features, crs->kind == GeoJsonCrs::Wgs84, counts);
    if (crs->kind == GeoJsonCrs::Local && frame.offset != Vec2{} && !features.empty()) {
        log.file(Severity::Info, "geojson-recentred", features.front().file, {},
                 "the plan lies more than 10 km from its origin; it is moved by (" + formatNumber(-frame.offset.x) + ", " +
                     formatNumber(-frame.offset.y) + ") m so that its south-west corner is (0, 0)");
    }
    Building building;
    building.name = !options.buildingName.empty() ? options.buildingName : buildingNameOf(features, input);
    building.id = slugOf(building.name, "building");
    if (frame.origin) {
        building.georeference.origin = frame.origin;
        building.northAngleDeg = 90.0 - frame.origin->rotationDeg;  // x east (or grid east), y north
    }
    VertexSnapper snapper(options.snapTolerance);
    const MappingContext context{options, frame, snapper, log};
    if (imdf) {
        if (!options.mappingFile.empty()) {
            log.file(Severity::Warning, "geojson-mapping-ignored", options.mappingFile, {},
                     "the input is IMDF, whose feature types say what each feature is; the mapping file is not used");
        }
        mapImdf(features, context, building);
    } else if (!options.mappingFile.empty()) {
        const std::optional<FeatureMapping> mapping = readFeatureMapping(options.mappingFile, log);
        if (!mapping) return result;
        mapGenericFeatures(features, context, building, &*mapping);
    } else {
        mapGenericFeatures(features, context, building);
    }
    if (!log.hasErrors()) result.building = std::move(building);
    return result;
}

}  // namespace libfloor
