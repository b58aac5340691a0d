// SPDX-License-Identifier: Apache-2.0
// libfloor_rt for Python: the runtime (Apache-2.0, no libfloor) as an importable module.

#include "bindings.hpp"

PYBIND11_MODULE(libfloor_rt, m) {
    m.doc() = "The libfloor runtime: map bundles, sensor logs, the particle-filter localizer and routing";
    libfloor::rt::python::bindBundle(m);
    libfloor::rt::python::bindEvents(m);
    libfloor::rt::python::bindLocalizer(m);
    libfloor::rt::python::bindRouting(m);
}
