// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The slab area of one floor (its add polygons minus its remove polygons) with a fast exact
// point-in-area test: polygon edges are bucketed in horizontal bands, so the crossing-number
// test at a point only looks at the edges whose y range contains it.

#include <libfloor/model/building.hpp>

#include <cstdint>
#include <vector>

namespace libfloor {

class FloorArea {
public:
    FloorArea() = default;
    explicit FloorArea(const std::vector<FloorPolygon>& polygons);

    bool contains(Vec2 point) const;
    // 0 inside; otherwise the distance to the nearest edge of an add polygon (the area's outline
    // when there are no remove polygons). Linear in the number of edges.
    double distanceOutside(Vec2 point) const;
    bool empty() const { return m_edges.empty(); }

private:
    struct Edge {
        Vec2 a;
        Vec2 b;
        std::uint32_t polygon = 0;
        bool remove = false;
    };
    std::vector<Edge> m_edges;                 // grouped by polygon
    double m_minY = 0.0;
    double m_bandHeight = 1.0;
    std::vector<std::uint32_t> m_bandStart;    // CSR offsets into m_bandEdges
    std::vector<std::uint32_t> m_bandEdges;    // edge indices, ascending (so grouped by polygon)
};

}  // namespace libfloor
