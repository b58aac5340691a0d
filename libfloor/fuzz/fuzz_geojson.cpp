// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer target: the GeoJSON/IMDF importer on one file of arbitrary bytes (generic GeoJSON,
// or IMDF when its features carry "feature_type"; CRS from the file: CRS84, local metres or an
// EPSG code through PROJ). It must never crash, hang or trip a sanitizer, and keeps the
// importers' promises (fuzz_common.hpp: named diagnostics, a building exactly when there is no
// error, and that building saved as a floorplan reads back without an error).

#include "fuzz_common.hpp"

#include <libfloor/import/geojson_import.hpp>

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    const std::filesystem::path file = libfloor::fuzz::scratchFolder("geojson") / "plan.geojson";
    libfloor::fuzz::writeFile(file, bytes);
    libfloor::fuzz::checkImport(libfloor::importGeoJson(file.string()));
    return 0;
}
