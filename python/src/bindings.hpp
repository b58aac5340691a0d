// SPDX-License-Identifier: Apache-2.0
#pragma once

// The module's parts, one per concept; module.cpp calls them in this order (later parts use the
// types earlier ones registered).

#include <pybind11/pybind11.h>

namespace libfloor::rt::python {

void bindBundle(pybind11::module_& m);     // Bundle: floors, rooms and places, mesh, access points
void bindEvents(pybind11::module_& m);     // sensor events and read_log (every supported format)
void bindLocalizer(pybind11::module_& m);  // Localizer: push, estimate, particles; replay()
void bindRouting(pybind11::module_& m);    // Router: route()

}  // namespace libfloor::rt::python
