// SPDX-License-Identifier: Apache-2.0
#pragma once

// The navigation mesh as the bundle stores it and the runtime maps it in place (thesis 3.6):
// triangles only, each with exactly one surface class and the element it came from, shared-edge
// adjacency across floors (stairs join both floors edge to edge), and elevators as explicit
// links between their cabin triangles on each floor served.
//
// Record layouts (little-endian, no padding, 4-byte aligned arrays):
//
//   NavVertex        12 bytes  float32 x, y, z         building frame, metres, z absolute
//   NavTriangle      36 bytes  uint32  v[3]            vertex indices, counter-clockwise seen from above
//                              int32   neighbour[3]    triangle across edge (v[i], v[(i+1)%3]); -1 = boundary
//                              uint16  floor           index into the floor table (stairs: their lower floor)
//                              uint8   surfaceClass    NavSurfaceClass
//                              uint8   flags           NavTriangleFlags bits
//                              uint32  element         index into the element-id table
//                              float32 area            m², of the 3D triangle
//   NavElevatorStop  16 bytes  uint32  element         the elevator (element-id table)
//                              uint16  floor           the floor served
//                              uint16  order           0, 1, 2 ... from the lowest stop up
//                              uint32  firstCabin      index into the cabin-triangle list
//                              uint32  cabinCount      cabin triangles of this stop
//   cabin triangles   4 bytes  uint32                  triangle indices, grouped by stop
//
// Stops are sorted by elevator (element index) and then by order; the stops of one elevator are
// consecutive. Floor and element ids are strings kept beside these arrays (the bundle's string
// tables); the runtime needs only their indices.

#include <libfloor_rt/nav_surface_class.hpp>

#include <bit>
#include <cstdint>
#include <span>

namespace libfloor::rt {

static_assert(std::endian::native == std::endian::little, "the navigation mesh records are little-endian");


enum NavTriangleFlags : std::uint8_t {
    kNavRestricted = 1,    // staff only: keep out of public routes
    kNavNoWheelchair = 2,  // stairs and escalators
};

inline constexpr std::int32_t kNavNoNeighbour = -1;

struct NavVertex {
    float x = 0.0f;
    float y = 0.0f;
    float z = 0.0f;
};

struct NavTriangle {
    std::uint32_t v[3] = {0, 0, 0};
    std::int32_t neighbour[3] = {kNavNoNeighbour, kNavNoNeighbour, kNavNoNeighbour};
    std::uint16_t floor = 0;
    std::uint8_t surfaceClass = 0;
    std::uint8_t flags = 0;
    std::uint32_t element = 0;
    float area = 0.0f;
};

struct NavElevatorStop {
    std::uint32_t element = 0;
    std::uint16_t floor = 0;
    std::uint16_t order = 0;
    std::uint32_t firstCabin = 0;
    std::uint32_t cabinCount = 0;
};

static_assert(sizeof(NavVertex) == 12);
static_assert(sizeof(NavTriangle) == 36);
static_assert(sizeof(NavElevatorStop) == 16);

// Non-owning view over the arrays, e.g. mapped from a bundle.
struct NavMeshView {
    std::uint16_t floorCount = 0;
    std::span<const NavVertex> vertices;
    std::span<const NavTriangle> triangles;
    std::span<const NavElevatorStop> elevatorStops;
    std::span<const std::uint32_t> cabinTriangles;
};

}  // namespace libfloor::rt
