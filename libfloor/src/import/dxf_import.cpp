// SPDX-License-Identifier: GPL-3.0-or-later
// DXF entities → features with a "layer" property, in metres → the GeoJSON role mapping.
#include <libfloor/import/dxf_import.hpp>

#include "bar_polygons.hpp"
#include "dxf_layers.hpp"
#include "dxf_source.hpp"
#include "geojson_mapping.hpp"

#include <libfloor/validate/validate.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <numbers>
#include <set>

namespace libfloor {

namespace {

using namespace geojson;

constexpr double kMaxWallPolygonWidth = 1.0;  // m: closed wall polylines wider than this are wall outlines, not one wall

std::string upper(std::string text) {
    std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
    return text;
}

bool needsPolygon(FeatureRole role) { return role != FeatureRole::Wall && role != FeatureRole::Ignore; }

class DxfConverter {
public:
    DxfConverter(const std::string& path, const dxf::Drawing& drawing, const FeatureMapping& mapping, double unit,
                 const DxfImportOptions& options, ImportLog& log)
        : m_path(path), m_drawing(drawing), m_mapping(mapping), m_unit(unit), m_options(options), m_log(log) {
        // DXF layer names are case-insensitive: "a-wall" in the drawing is the mapping's "A-WALL".
        for (const auto& [layer, role] : mapping.values) m_layers.emplace(upper(layer), layer);
    }

    std::vector<SourceFeature> run() {
        for (const dxf::Entity& e : m_drawing.entities) convert(e);
        for (const dxf::Entity& e : m_drawing.unread) notRead(e);
        report();
        return std::move(m_features);
    }

private:
    struct Unmapped {
        std::size_t count = 0;
        const dxf::Entity* first = nullptr;
    };

    Position metres(Vec2 p) const { return {p.x * m_unit, p.y * m_unit}; }

    void warn(const std::string& code, const dxf::Entity& e, const std::string& message, std::string hint = {}) {
        m_log.file(Severity::Warning, code, m_path, {}, dxf::describe(e) + ": " + message, std::move(hint));
    }

    // The mapping's name for the entity's layer, marked used; nullptr (and the entity counted
    // with its layer's unmapped ones) when the mapping does not name the layer.
    const std::string* mappedLayer(const dxf::Entity& e) {
        const auto known = m_layers.find(upper(e.layer));
        if (known == m_layers.end()) {
            Unmapped& unmapped = m_unmapped[e.layer];
            if (unmapped.count++ == 0) unmapped.first = &e;
            return nullptr;
        }
        m_used.insert(known->second);
        return &known->second;
    }

    void convert(const dxf::Entity& e) {
        const std::string* layer = mappedLayer(e);
        if (layer == nullptr) return;
        const FeatureRole role = m_mapping.values.at(*layer);
        SourceFeature f;
        f.file = m_path;
        f.index = m_features.size();
        f.id = dxf::describe(e);
        f.properties = {{"layer", *layer}, {"level", 0}};
        if (!e.handle.empty()) f.properties["handle"] = e.handle;
        if (e.type == "INSERT") {
            if (role == FeatureRole::Ignore) return;
            if (role != FeatureRole::Door && role != FeatureRole::Window) {
                warn("dxf-insert-role", e, "block '" + e.block + "' is inserted on a " + std::string(roleName(role)) +
                                               " layer; only door and window layers read blocks, so it is left out",
                     "explode the block, or map its layer to door or window");
                return;
            }
            std::optional<std::vector<Position>> ring = openingOf(e);
            if (!ring) return;
            f.geometry.type = "Polygon";
            f.geometry.polygons.push_back({{Ring{std::move(*ring), {}}}, {}});
            m_features.push_back(std::move(f));
            return;
        }
        std::vector<Position> points;
        for (const Vec2 p : e.points) {
            const Position q = metres(p);
            if (points.empty() || !(points.back() == q)) points.push_back(q);
        }
        if (e.closed && points.size() > 1 && points.front() == points.back()) points.pop_back();
        if (points.size() < 2) {
            warn("dxf-degenerate", e, "has fewer than two distinct points; it is left out");
            return;
        }
        bool polygon = e.closed && points.size() >= 3;
        if (polygon && role == FeatureRole::Wall) {
            std::vector<Vec2> ring;
            for (const Position& p : points) ring.push_back({p.x, p.y});
            if (barOf(ring).thickness > kMaxWallPolygonWidth) {
                polygon = false;  // a closed run of wall centre lines
                points.push_back(points.front());
            }
        }
        if (!polygon && needsPolygon(role)) {
            warn("dxf-open-outline", e, "is on " + std::string(roleName(role)) + " layer '" + *layer + "' but is " +
                                            (e.closed ? "closed with under three corners" : "open") +
                                            "; a " + std::string(roleName(role)) + " needs a closed polyline or a circle" +
                                            (role == FeatureRole::Door || role == FeatureRole::Window ? " (or a door block INSERT)" : "") +
                                            ", so it is left out");
            return;
        }
        if (polygon) {
            f.geometry.type = "Polygon";
            f.geometry.polygons.push_back({{Ring{std::move(points), {}}}, {}});
        } else {
            f.geometry.type = "LineString";
            f.geometry.lines.push_back({std::move(points), {}});
        }
        m_features.push_back(std::move(f));
    }

    // TEXT, HATCH, DIMENSION, ...: counted with the unmapped layers, else reported once per type.
    void notRead(const dxf::Entity& e) {
        const std::string* layer = mappedLayer(e);
        if (layer == nullptr || m_mapping.values.at(*layer) == FeatureRole::Ignore) return;
        Unmapped& unread = m_unread[e.type];
        if (unread.count++ == 0) unread.first = &e;
    }

    // The opening of a door or window block: its extent along the block's x axis at y = 0, as a
    // rectangle one wall thickness deep, placed by the INSERT.
    std::optional<std::vector<Position>> openingOf(const dxf::Entity& e) {
        const auto block = m_drawing.blocks.find(e.block);
        if (block == m_drawing.blocks.end()) {
            warn("dxf-missing-block", e, "inserts block '" + e.block + "', which the drawing does not define; it is left out");
            return std::nullopt;
        }
        double low = std::numeric_limits<double>::infinity();
        double high = -std::numeric_limits<double>::infinity();
        for (const dxf::Entity& part : block->second.entities) {
            if (part.type == "INSERT") {
                warn("dxf-nested-insert", part, "is an INSERT inside block '" + e.block + "'; nested blocks are not read");
                continue;
            }
            for (const Vec2 p : part.points) {
                low = std::min(low, p.x - block->second.base.x);
                high = std::max(high, p.x - block->second.base.x);
            }
        }
        const double width = (high - low) * std::abs(e.scale.x) * m_unit;
        if (!std::isfinite(width) || width < 0.01) {
            warn("dxf-door-block", e, "block '" + e.block + "' spans under 1 cm along its x axis, so it gives no opening; it is left out",
                 "draw door blocks with the opening along the block's x axis from the base point");
            return std::nullopt;
        }
        const double angle = e.rotationDeg * std::numbers::pi / 180.0;
        const Vec2 axis{std::cos(angle), std::sin(angle)};
        const auto place = [&](double x) {
            const double s = x * e.scale.x;
            return Vec2{(e.insertion.x + axis.x * s) * m_unit, (e.insertion.y + axis.y * s) * m_unit};
        };
        const Vec2 a = place(low);
        const Vec2 b = place(high);
        const double half = m_options.wallThickness / 2.0;
        const Vec2 n{-axis.y * half, axis.x * half};
        return std::vector<Position>{{a.x - n.x, a.y - n.y}, {b.x - n.x, b.y - n.y}, {b.x + n.x, b.y + n.y}, {a.x + n.x, a.y + n.y}};
    }

    void report() {
        for (const auto& [layer, unmapped] : m_unmapped) {
            warn("dxf-unmapped-layer", *unmapped.first,
                 std::to_string(unmapped.count) + " entit" + (unmapped.count == 1 ? "y" : "ies") + " on layer '" + layer + "', which " +
                     m_mapping.file + " does not map, are left out (the first is this one)",
                 "add \"" + layer + "\": \"<role>\" to the mapping's layers (" + roleNames() + ")");
        }
        for (const auto& [type, unread] : m_unread) {
            warn("dxf-entity-not-read", *unread.first,
                 std::to_string(unread.count) + " " + type + " entit" + (unread.count == 1 ? "y" : "ies") +
                     " on mapped layers are not read (the first is this one)",
                 "map its layer to ignore, or draw what it shows as lines, polylines or circles");
        }
        std::string unmappedList;
        for (const auto& [layer, unmapped] : m_unmapped) {
            unmappedList += (unmappedList.empty() ? "" : ", ") + layer + " (" + std::to_string(unmapped.count) + ")";
        }
        for (const std::string& layer : m_drawing.layerTable) {
            const bool mapped = m_layers.contains(upper(layer));
            if (!mapped && !m_unmapped.contains(layer)) unmappedList += (unmappedList.empty() ? "" : ", ") + layer + " (0)";
        }
        m_log.file(Severity::Info, "dxf-layer-report", m_path, {},
                   "layers nothing maps (entities in model space): " + (unmappedList.empty() ? std::string("none") : unmappedList));
        for (const auto& [layer, role] : m_mapping.values) {
            if (!m_used.contains(layer)) {
                m_log.file(Severity::Info, "dxf-layer-unused", m_mapping.file, {},
                           "layer '" + layer + "' (" + std::string(roleName(role)) + ") has no entity in the drawing's model space");
            }
        }
    }

    const std::string& m_path;
    const dxf::Drawing& m_drawing;
    const FeatureMapping& m_mapping;
    double m_unit;
    const DxfImportOptions& m_options;
    ImportLog& m_log;
    std::map<std::string, std::string> m_layers;  // upper-case name → the mapping's spelling
    std::map<std::string, Unmapped> m_unmapped;   // by the drawing's spelling
    std::map<std::string, Unmapped> m_unread;     // entity types not read, on mapped layers
    std::set<std::string> m_used;
    std::vector<SourceFeature> m_features;
};

bool optionsUsable(const DxfImportOptions& options, ImportLog& log) {
    if (options.layersFile.empty()) {
        log.file(Severity::Error, "invalid-option", "options", {}, "a DXF import needs a layers mapping (--layers FILE.json)");
        return false;
    }
    return sharedImportOptionsUsable(options.floorHeight, options.wallThickness, options.doorTolerance, options.snapTolerance, log);
}

}  // namespace

ImportResult importDxf(const std::string& path, const DxfImportOptions& options) {
    ImportResult result;
    ImportLog log(result.diagnostics);
    if (!optionsUsable(options, log)) return result;
    const std::optional<FeatureMapping> mapping = dxf::readLayerMapping(options.layersFile, log);
    if (!mapping) return result;
    const std::optional<dxf::Drawing> drawing = dxf::readDrawing(path, log);
    if (!drawing) return result;
    const std::optional<double> unit = drawing->insUnits ? dxf::metresPerUnit(*drawing->insUnits) : std::nullopt;
    if (!unit) {
        log.file(Severity::Error, "dxf-units", path, "$INSUNITS",
                 drawing->insUnits ? "$INSUNITS is " + std::to_string(*drawing->insUnits) +
                                         ", which is no unit this importer reads (1 inch, 2 foot, 4 mm, 5 cm, 6 m, 14 dm)"
                                   : std::string("the header gives no $INSUNITS (or 0, unitless), so the drawing's scale is unknown"),
                 "set the drawing's units (INSUNITS) to millimetres, centimetres or metres and save it again");
        return result;
    }
    std::vector<SourceFeature> features = DxfConverter(path, *drawing, *mapping, *unit, options, log).run();
    if (features.empty()) {
        log.file(Severity::Error, "dxf-empty", path, {}, "no entity of the model space lies on a layer the mapping reads",
                 "map the drawing's layers in " + options.layersFile + " (the dxf-layer-report note lists them)");
        return result;
    }
    const Frame frame = makeFrame(features, false, [](const SourceFeature&) { return true; });
    if (frame.offset != Vec2{}) {
        log.file(Severity::Info, "dxf-recentred", path, {},
                 "the plan lies more than 10 km from its origin; it is moved by (" + formatNumber(-frame.offset.x) + ", " +
                     formatNumber(-frame.offset.y) + ") m so that its south-west corner is (0, 0)");
    }
    GeoJsonImportOptions mapped;
    mapped.floorHeight = options.floorHeight;
    mapped.wallMaterial = options.wallMaterial;
    mapped.wallThickness = options.wallThickness;
    mapped.doorTolerance = options.doorTolerance;
    mapped.snapTolerance = options.snapTolerance;
    Building building;
    if (!options.buildingName.empty()) {
        building.name = options.buildingName;
    } else {
        building.name = std::filesystem::path(path).filename().string();
        for (const std::string suffix : {".dxf", ".DXF"}) {
            if (building.name.size() > suffix.size() && building.name.ends_with(suffix)) building.name.resize(building.name.size() - suffix.size());
        }
    }
    building.id = slugOf(building.name, "building");
    VertexSnapper snapper(options.snapTolerance);
    const MappingContext context{mapped, frame, snapper, log};
    mapGenericFeatures(features, context, building, &*mapping);
    if (log.hasErrors()) return result;
    // What the mapping made is checked here, so that no DXF import hands on a building that
    // fails validation: its errors become the import's, naming the element.
    bool valid = true;
    for (const Diagnostic& d : validateBuilding(building)) {
        if (d.severity != Severity::Error) continue;
        valid = false;
        Diagnostic e = d;
        e.message = path + ": the imported plan fails validation: " + d.message;
        log.add(std::move(e));
    }
    if (valid) result.building = std::move(building);
    return result;
}

}  // namespace libfloor
