// SPDX-License-Identifier: Apache-2.0
#pragma once

// A bundle file opened for Python: the bytes (mapped), the decoded bundle and the localizer's
// view of it, kept together behind one shared pointer so that every Python object built on it
// (a Localizer, a Router) keeps all three alive.

#include <libfloor_rt/bundle_reader.hpp>
#include <libfloor_rt/localizer/localizer_map.hpp>
#include <libfloor_rt/map_bundle.hpp>

#include <memory>
#include <string>

namespace libfloor::rt::python {

struct OpenedBundle {
    std::string path;
    BundleFile file;
    MapBundle bundle;
    LocalizerMap map;
};

// Throws BundleError (Python: libfloor_rt.BundleError) naming the file and what is wrong.
std::shared_ptr<OpenedBundle> openBundle(const std::string& path);

}  // namespace libfloor::rt::python
