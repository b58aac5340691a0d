// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Checks a building model for everything a building operator can fix: each diagnostic names the
// element id, its JSON pointer, what is wrong and how to fix it (docs/validation.md lists codes).

#include <libfloor/diagnostics.hpp>
#include <libfloor/model/building.hpp>

#include <vector>

namespace libfloor {

struct ValidationOptions {
    double stairEndTolerance = 0.05;  // metres a stair's end may miss the floor it joins
    double minWallLength = 0.01;      // shorter walls are zero-length for all practical purposes
};

// Errors and warnings in file order. An empty list, or warnings only, means the building can be
// compiled.
std::vector<Diagnostic> validateBuilding(const Building& building, const ValidationOptions& options = {});

}  // namespace libfloor
