// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The plan symbols of openings and vertical connections, as lines, arcs and quads in the
// building frame (metres, y up). Drawing them is floor_svg.cpp's business.

#include <libfloor/model/building.hpp>

#include <array>
#include <optional>
#include <vector>

namespace libfloor {

using Segment2 = std::array<Vec2, 2>;
using Quad2 = std::array<Vec2, 4>;

// Where an opening sits in its wall: the axis, its normal and the stretch along it.
struct WallOpeningFrame {
    Vec2 along;        // unit, wall start -> end
    Vec2 left;         // unit, left of along
    Vec2 nearCentre;   // opening's near edge on the centre line
    Vec2 farCentre;    // far edge
    double halfThickness = 0.0;
};

// nullopt for a zero-length or non-finite wall.
std::optional<WallOpeningFrame> openingFrame(const Wall& wall, double offset, double width);

// The rectangle of the opening across the whole wall, `extra` wider on each face.
Quad2 openingQuad(const WallOpeningFrame& frame, double extra);

// A quarter circle: the leaf swings about `hinge` from `closedTip` (across the opening) to
// `openTip` (perpendicular to the wall).
struct SwingArc {
    Vec2 hinge;
    Vec2 closedTip;
    Vec2 openTip;
    double radius = 0.0;
};

struct DoorSymbol {
    std::vector<Segment2> leaves;   // open swing leaves, sliding leaves
    std::vector<SwingArc> arcs;     // swing: one, double swing: two
    std::optional<Vec2> revolvingCentre;
    double revolvingRadius = 0.0;
    std::vector<Segment2> jambs;    // the opening's ends across the wall
};

// Swing: hinge at the near or far edge (Door::hingeAtEnd), leaf on the side Door::opensLeft
// says. Double swing: two half-width leaves hinged at both edges. Sliding: a leaf parallel to
// the wall on the opening side. Revolving: a circle. Opening: the jambs only.
DoorSymbol doorSymbol(const WallOpeningFrame& frame, const Door& door);

struct WindowSymbol {
    std::vector<Segment2> lines;    // the two glazing lines and the jambs
};

WindowSymbol windowSymbol(const WallOpeningFrame& frame);

struct StairSymbol {
    std::vector<Quad2> outlines;    // one per quad
    std::vector<Segment2> treads;   // stairs: a line per tread; escalators: steps; ramps: none
    std::vector<Vec2> path;         // centre line from the low end to the high end
};

// nullopt when the stair has no quads or non-finite points.
std::optional<StairSymbol> stairSymbol(const Stair& stair);

// A point well inside a simple polygon for its label: the area centroid when it lies inside,
// otherwise the middle of the widest inside stretch of the horizontal line through it.
Vec2 labelPoint(const std::vector<Vec2>& polygon);

bool pointInPolygon(Vec2 point, const std::vector<Vec2>& polygon);

}  // namespace libfloor
