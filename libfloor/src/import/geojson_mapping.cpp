// SPDX-License-Identifier: GPL-3.0-or-later
#include "geojson_mapping.hpp"

#include <libfloor/model/enum_names.hpp>

namespace libfloor::geojson {

WallMaterial wallMaterialOf(const SourceFeature& f, const MappingContext& context) {
    const std::string name = textProperty(f.properties, "material");
    if (name.empty()) return context.options.wallMaterial;
    if (const std::optional<WallMaterial> material = enumFromString<WallMaterial>(name)) return *material;
    context.log.feature(Severity::Warning, "geojson-wall-material", f, f.pointer + "/properties/material",
                        "material '" + name + "' is not a wall material of the format; " +
                            std::string(toString(context.options.wallMaterial)) + " is used");
    return context.options.wallMaterial;
}

void addOutline(const std::vector<std::vector<std::vector<Vec2>>>& polygons, const std::string& name, Floor& floor,
                int& outlineNumber) {
    for (std::size_t p = 0; p < polygons.size(); ++p) {
        const std::string id = floor.id + "-outline-" + std::to_string(++outlineNumber);
        for (std::size_t r = 0; r < polygons[p].size(); ++r) {
            FloorPolygon polygon;
            polygon.id = r == 0 ? id : id + "-hole-" + std::to_string(r);
            polygon.name = name;
            polygon.role = r == 0 ? PolygonRole::Add : PolygonRole::Remove;
            polygon.points = polygons[p][r];
            floor.polygons.push_back(std::move(polygon));
        }
    }
}

void appendRingSegments(const std::vector<Vec2>& ring, WallMaterial material, std::vector<WallSegment>& segments) {
    for (std::size_t i = 0; i < ring.size(); ++i) segments.push_back({ring[i], ring[(i + 1) % ring.size()], material});
}

std::optional<Vec2> firstPoint(const SourceFeature& feature, const Frame& frame) {
    if (feature.geometry.points.empty()) return std::nullopt;
    return frame.toPlan(feature.geometry.points.front().position);
}

std::string formatNumber(double value) { return nlohmann::json(value).dump(); }

}  // namespace libfloor::geojson
