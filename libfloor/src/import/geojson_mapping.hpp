// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The two mappings from read features onto the building model (docs/mapcompiler.md, "import
// geojson"), and the pieces they share.

#include "floor_walls.hpp"
#include "geojson_frame.hpp"
#include "geojson_source.hpp"
#include "vertex_snapping.hpp"

#include <libfloor/import/geojson_import.hpp>

#include <string>
#include <vector>

namespace libfloor::geojson {

struct MappingContext {
    const GeoJsonImportOptions& options;
    const Frame& frame;
    VertexSnapper& snapper;  // one for the whole import: floors share their plan coordinates
    ImportLog& log;
};

// IMDF features of every file, in file order → floors, rooms, walls, doors, POIs, elevators.
void mapImdf(const std::vector<SourceFeature>& features, const MappingContext& context, Building& building);

struct FeatureMapping;

// Features that name their floor in a property → floors, rooms, walls, POIs; with a mapping
// file, by the role the mapping gives each feature (role_mapping.hpp).
void mapGenericFeatures(const std::vector<SourceFeature>& features, const MappingContext& context, Building& building,
                        const FeatureMapping* mapping = nullptr);

// The exterior of each polygon as an Add FloorPolygon "<floor>-outline-<p>", its holes as
// Remove "<floor>-outline-<p>-hole-<h>"; p continues from `outlineNumber`, h counts from 1.
void addOutline(const std::vector<std::vector<std::vector<Vec2>>>& polygons, const std::string& name, Floor& floor,
                int& outlineNumber);

// One segment per edge of the ring, the closing edge included.
void appendRingSegments(const std::vector<Vec2>& ring, WallMaterial material, std::vector<WallSegment>& segments);

// The feature's `material` property as a wall material; none: the import's default; an unknown
// name: the default, with a warning naming the feature.
WallMaterial wallMaterialOf(const SourceFeature& feature, const MappingContext& context);

// The first Point of the feature's geometry, in building-frame metres.
std::optional<Vec2> firstPoint(const SourceFeature& feature, const Frame& frame);

// The shortest text that reads back to the same number ("0.3", "4").
std::string formatNumber(double value);

}  // namespace libfloor::geojson
