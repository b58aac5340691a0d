// SPDX-License-Identifier: Apache-2.0
#pragma once

// The graph A* searches: the mesh's triangles merged into convex polygons when the router is
// set up. The triangles keep their 2 m edge bound for Wi-Fi interpolation; the search needs
// far fewer nodes (Detour searches convex polygons for the same reason). Only triangles that
// cost and exclude alike are merged: same floor, element, surface class and flags (so a
// profile, a closure or a restriction keeps or drops a whole polygon), in one plane (so a
// straight line across the polygon is a straight line on the ground), and never those of a
// one-way element (the height along a line there must be checked triangle by triangle).
// Inside a convex polygon the straight line between two points stays in it, so the search
// costs a stretch across a polygon as that line, travelled at the polygon's speed.

#include <cmath>
#include <cstdint>
#include <vector>

namespace libfloor::rt {
class Router;
}

namespace libfloor::rt::detail {

struct SearchPoint {
    double x = 0.0, y = 0.0, z = 0.0;
};

// A crossing from one polygon into a neighbour: one shared triangle edge, shrunk by the
// router's clearance at its wall corners (as the string pulling will see it).
struct SearchPortal {
    std::uint32_t toPolygon = 0;
    std::uint32_t fromTriangle = 0, toTriangle = 0;  // the triangles on either side of the edge
    SearchPoint right, left;                         // the shrunk portal's ends
    bool directionAllows = true;                     // one-way escalators permit this step
};

// An elevator link that starts in a polygon (its boarding anchor triangle lies in it).
struct SearchElevatorLink {
    std::uint32_t fromTriangle = 0;
    std::uint32_t link = 0;  // index into router.elevatorLinks(fromTriangle)
};

// Where the floor changes: the bounding box of one connector's floor-changing edges (a stair's
// top edge, an escalator's or ramp's) or of one elevator's stop anchors, seen from above.
// Every way between two floors passes one of them, which makes A*'s bound on the horizontal
// way to a destination on another floor the detour over the nearest of them (far sharper than
// the straight line, and still never more than the way itself).
struct FloorChangeBox {
    double minX = 0.0, minY = 0.0, maxX = 0.0, maxY = 0.0;
    double distance(double x, double y) const {
        const double dx = x < minX ? minX - x : x > maxX ? x - maxX : 0.0;
        const double dy = y < minY ? minY - y : y > maxY ? y - maxY : 0.0;
        return std::sqrt(dx * dx + dy * dy);
    }
};

struct SearchGraph {
    std::vector<std::uint32_t> polygonOf;      // per triangle
    std::vector<std::uint32_t> firstTriangle;  // per polygon + 1: its range in `triangles`
    std::vector<std::uint32_t> triangles;      // triangles by polygon (ascending within one)
    std::vector<std::uint32_t> firstPortal;    // per polygon + 1: its range in `portals`
    std::vector<SearchPortal> portals;
    std::vector<std::uint32_t> firstLink;      // per polygon + 1: its range in `links`
    std::vector<SearchElevatorLink> links;
    std::vector<std::uint16_t> polygonFloor;   // per polygon
    std::vector<FloorChangeBox> floorChanges;
    // Per portal: the shortest way on its floor (metres seen from above, never more) from it to
    // the nearest floor change (an edge between floors or an elevator stop's anchor). A way to
    // another floor walks at least that far first; Dijkstra over the portals at set-up.
    std::vector<float> toFloorChange;

    std::size_t polygonCount() const { return firstTriangle.empty() ? 0 : firstTriangle.size() - 1; }
};

// Built once per router from its mesh, boundary vertices, directions, elevator links and
// clearance; deterministic (the same mesh gives the same polygons).
SearchGraph buildSearchGraph(const Router& router);

}  // namespace libfloor::rt::detail
