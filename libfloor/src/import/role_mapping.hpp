// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Plain GeoJSON features mapped by a mapping file (feature_mapping.hpp) onto what they are:
// wall polygons become centre-line walls with the polygon's thickness, door and window
// polygons openings on the wall they cut, stair polygons stairs between two floors, elevator
// polygons at one place on several floors one elevator, rooms, corridors and furniture rooms.

#include "feature_mapping.hpp"
#include "geojson_mapping.hpp"

#include <map>
#include <string>
#include <vector>

namespace libfloor::geojson {

class RoleMapper {
public:
    RoleMapper(const FeatureMapping& mapping, const MappingContext& context, Building& building)
        : m_mapping(mapping), m_ctx(context), m_log(context.log), m_building(building) {}

    // One feature with a usable geometry, on the floor at `floorIndex`.
    void map(const SourceFeature& feature, std::size_t floorIndex);

    // After every feature: openings onto the walls, stairs, elevators, and the report of the
    // values the mapping does not know.
    void finish();

private:
    struct Pending {
        const SourceFeature* feature = nullptr;
        std::size_t floor = 0;
        FeatureRole role = FeatureRole::Ignore;
        std::vector<Vec2> ring;  // the exterior, in the plan
    };
    struct Unmapped {
        std::size_t count = 0;
        const SourceFeature* first = nullptr;
    };

    std::vector<std::vector<std::vector<Vec2>>> planPolygons(const SourceFeature& feature);
    void addWall(Floor& floor, Vec2 start, Vec2 end, double thickness, WallMaterial material);
    void mapWall(const SourceFeature& feature, Floor& floor);
    void addRoom(const SourceFeature& feature, std::size_t floorIndex, const std::string& kind, bool walkable);
    void placeOpening(const Pending& opening);
    void addStair(const Pending& stair);
    void addElevators();
    void report();
    WallMaterial materialOf(const SourceFeature& feature);
    std::string nextId(const std::string& prefix);

    const FeatureMapping& m_mapping;
    const MappingContext& m_ctx;
    ImportLog& m_log;
    Building& m_building;
    std::vector<Pending> m_pending;  // openings, stairs and elevators, in file order
    std::map<std::string, Unmapped> m_unmapped;
    std::map<FeatureRole, std::size_t> m_counts;
    std::map<std::string, int> m_numbers;  // by id prefix
};

}  // namespace libfloor::geojson
