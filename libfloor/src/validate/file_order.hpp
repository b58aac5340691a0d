// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Puts diagnostics in the order their JSON pointers appear in a file written by the io component
// (keys in the model's field order, array items by index), whatever order the checks ran in.

#include <libfloor/diagnostics.hpp>

#include <string>
#include <vector>

namespace libfloor::validation {

bool comesBeforeInFile(const std::string& pointerA, const std::string& pointerB);

// Stable: diagnostics at the same pointer keep the order they were reported in.
void sortInFileOrder(std::vector<Diagnostic>& diagnostics);

}  // namespace libfloor::validation
