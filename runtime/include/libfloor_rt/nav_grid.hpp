// SPDX-License-Identifier: Apache-2.0
#pragma once

// The navigation grid (thesis 3.5) as the runtime reads it: fixed-size little-endian records that
// a bundle stores and the runtime uses in place, plus O(log n) position lookup and neighbour access.
//
// Payload layout (one chunk; every offset from the start of the payload, all little-endian):
//
//   offset 0                 NavGridHeader (64 bytes)
//   header.vertexOffset      NavGridVertex[vertexCount]      (20 bytes each)
//   header.neighbourOffset   uint32 neighbours[neighbourCount]
//   header.rowOffset         uint32 rowStart[rowCount + 1]
//
// Each array starts on a multiple of 8 bytes, zero padded between. Vertices are sorted by grid row
// j, then column i, then z: the vertices of row j are [rowStart[j], rowStart[j+1]), and the vertices
// of one column (all floors, stairs and elevator levels above one grid point) are adjacent and
// ascend in z. So "position -> vertex" is one row lookup, a binary search for the column and a
// short scan in z — with 4 bytes per row instead of a hash table of 8+ bytes per vertex.
//
// Vertex positions: x = originX + xCm / 100, y = originY + yCm / 100 (metres, building frame);
// every x and y is a multiple of the spacing gs (spacingCm), so column i = xCm / spacingCm and
// row j = yCm / spacingCm. 16 bits per axis cover 655 m at any spacing (thesis L5545). z is the
// absolute height in metres as a float: floor and elevator vertices sit on their level, stair,
// ramp and escalator vertices keep the unrounded height of the slope (thesis L5495–L5503).
//
// Edges: vertex v's neighbours are neighbours[firstNeighbour, firstNeighbour + neighbourCount):
// first the planar ones in direction order E, NE, N, NW, W, SW, S, SE (each present at most
// once; on a stair the neighbour in a direction lies a little higher or lower), then the one
// above and the one below (elevators only). At most 10 (thesis L5535). Edges are symmetric.
// Why a flat array and not the thesis's fixed 10 slots (L5555): open space averages about 7.5
// neighbours, so 4 bytes of offset plus 4 per neighbour (~34 B) beat 10 fixed 4-byte slots (40 B),
// and nothing limits later edge kinds. Edge length and heading follow from the positions.

#include <libfloor_rt/status.hpp>

#include <libfloor_rt/nav_surface_class.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

namespace libfloor::rt {


// NavGridVertex::flags bits.
enum NavVertexFlag : std::uint8_t {
    kNavDoor = 1,           // in a door opening (from the plan, or estimated: see kNavDoorEstimated)
    kNavOutdoor = 2,        // GPS may be trusted here
    kNavExterior = 4,       // fewer than 8 planar neighbours: next to an obstacle (thesis L6026)
    kNavDoorEstimated = 8,  // the door flag comes from the covariance estimate (thesis L5419)
    kNavShaft = 16,         // an elevator vertex between two served floors
};

inline constexpr std::uint32_t kNavGridLayoutVersion = 1;
inline constexpr std::uint32_t kNoVertex = 0xFFFFFFFFu;
inline constexpr std::size_t kNavMaxNeighbours = 10;

struct NavGridHeader {
    std::int32_t originXCm;          // building-frame x of column 0, a multiple of spacingCm
    std::int32_t originYCm;          // building-frame y of row 0
    std::uint16_t spacingCm;         // gs
    std::uint16_t floorCount;        // NavGridVertex::floorIndex < floorCount (bundle floor order)
    float verticalSpacing;           // gsz, metres (elevator levels)
    std::uint32_t vertexCount;
    std::uint32_t neighbourCount;    // entries of the neighbour array (twice the edge count)
    std::uint32_t rowCount;
    std::uint32_t columnCount;       // every xCm / spacingCm < columnCount
    float importanceSigma;           // sigma_wall of (3.30), metres
    float importanceFloor;           // smallest stored importance (keeps (3.31) finite)
    std::uint32_t vertexOffset;      // byte offsets of the arrays in the payload
    std::uint32_t neighbourOffset;
    std::uint32_t rowOffset;
    std::uint32_t reserved[3];       // zero
};
static_assert(sizeof(NavGridHeader) == 64);

struct NavGridVertex {
    std::uint16_t xCm;               // from the header's origin
    std::uint16_t yCm;
    float z;                         // absolute, metres, unrounded on slopes
    std::uint32_t firstNeighbour;    // into the neighbour array
    std::uint16_t importance;        // (3.30) quantised: importance = value / 65535
    std::uint8_t flags;              // NavVertexFlag bits
    std::uint8_t neighbourCount;     // <= kNavMaxNeighbours
    std::uint8_t surfaceClass;       // NavSurfaceClass
    std::uint8_t floorIndex;         // the floor it belongs to (stairs and shafts: the lower floor)
    std::uint16_t reserved;          // zero
};
static_assert(sizeof(NavGridVertex) == 20);

struct NavPoint {
    double x = 0.0;
    double y = 0.0;
    double z = 0.0;
};

// Spans over the records; used on a bundle's payload in place (parseNavGrid) or over the vectors
// of libfloor's NavGrid. Every accessor expects an id < vertices.size().
struct NavGridView {
    NavGridHeader header{};
    std::span<const NavGridVertex> vertices;
    std::span<const std::uint32_t> neighbours;
    std::span<const std::uint32_t> rowStart;

    // The vertex of the grid point nearest to (x, y) whose z is closest to `z`, or kNoVertex when
    // that grid point has no vertex or the closest one is more than maxDz away (thesis L5592).
    std::uint32_t findVertex(double x, double y, double z, double maxDz = 1.0) const noexcept;

    // The vertices above one grid point, ascending in z (empty when none).
    std::span<const NavGridVertex> column(std::int64_t i, std::int64_t j) const noexcept;

    std::span<const std::uint32_t> neighboursOf(std::uint32_t v) const noexcept {
        const NavGridVertex& vertex = vertices[v];
        return neighbours.subspan(vertex.firstNeighbour, vertex.neighbourCount);
    }

    NavPoint position(std::uint32_t v) const noexcept;
    double importance(std::uint32_t v) const noexcept { return vertices[v].importance / 65535.0; }
    NavSurfaceClass surfaceClass(std::uint32_t v) const noexcept {
        return static_cast<NavSurfaceClass>(vertices[v].surfaceClass);
    }
    double spacing() const noexcept { return header.spacingCm / 100.0; }
    std::uint32_t vertexId(const NavGridVertex& vertex) const noexcept {
        return static_cast<std::uint32_t>(&vertex - vertices.data());
    }

    // Algorithm 1 building blocks (thesis 3.5.2).
    double edgeLength(std::uint32_t a, std::uint32_t b) const noexcept;   // (3.21), 3D
    double edgeHeading(std::uint32_t a, std::uint32_t b) const noexcept;  // (3.26), radians from +x
    // An edge up or down a stair's treads: Algorithm 1 counts it 2.5 times (thesis L5903).
    bool isStairEdge(std::uint32_t a, std::uint32_t b) const noexcept;

    // Every count, offset and index is inside its array, rows ascend and stay sorted, edges are
    // symmetric. O(vertices + neighbours); run once on untrusted data.
    Status check() const noexcept;
};

// Interprets a payload (see the layout above) in place: `payload` must outlive the view and start
// on an 8-byte boundary; the host must be little-endian (Status::InvalidArgument otherwise).
// Checks sizes and then NavGridView::check().
Status parseNavGrid(std::span<const std::byte> payload, NavGridView& view) noexcept;

}  // namespace libfloor::rt
