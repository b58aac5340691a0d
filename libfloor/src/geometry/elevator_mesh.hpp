// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Elevator shafts: a hollow closed box over the shaft polygon, from the lowest floor served to
// the ceiling of the highest, with walls, floor and roof elevatorWallThickness thick (the cavity
// is the shaft polygon inset by that thickness). A shaft too small for a cavity is solid.

#include <libfloor/geometry/building_mesh.hpp>

#include "geometry/planar.hpp"

#include <optional>
#include <string>
#include <vector>

namespace libfloor::detail {

struct ShaftSpan {
    Ring outline;             // counter-clockwise
    double bottomZ = 0.0;     // absolute: the lowest served floor's walking surface
    double topZ = 0.0;        // absolute: the highest served floor's elevation plus its height
    std::string lowestFloor;  // the floor the shaft's part is drawn with
};

// nullopt (with a diagnostic) when the shaft polygon or its floors are unusable.
std::optional<ShaftSpan> shaftSpan(const Building& building, std::size_t elevatorIndex,
                                   std::vector<Diagnostic>& diagnostics);

MeshPart buildElevatorShaft(const Elevator& elevator, const ShaftSpan& span, const GeometryOptions& options);

}  // namespace libfloor::detail
