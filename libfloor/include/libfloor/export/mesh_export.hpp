// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Writes the 3D building (geometry/building_mesh.hpp) as glTF 2.0 (.glb, or .gltf beside a
// .bin) or Wavefront OBJ (beside a .mtl), for viewers and 3D tools.
//
// Scene: a root node named after the building; per floor a node "floor:<floorId>"; under it one
// node per mesh class present ("<floorId>:walls", ":glass", ":windows", ":doors", ":slabs",
// ":stairs", ":escalators", ":elevators"); under that, in OBJ one group per element, named with
// the element's id, holding that element's triangles; in glTF one node and mesh per material,
// "<floorId>:<class>:<material>", holding the triangles of all that class's elements in that
// material (a few dozen meshes instead of thousands keep the export of large buildings to
// seconds). Materials: one per wall material and one per other class (display_palette.hpp),
// only those used.
//
// Frame: metres, y up, as glTF wants: a building point (x, y, z) (z up) is written as
// (x, z, -y). OBJ uses the same y-up frame. Shading is flat: every triangle has its own three
// vertices with the face normal. Degenerate triangles (no area) are left out.
//
// All files are written atomically (temporary file in the same directory, then renamed) and
// deterministically: the same mesh gives the same bytes.

#include <libfloor/geometry/building_mesh.hpp>
#include <libfloor/model/building.hpp>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace libfloor {

enum class MeshFormat {
    Glb,   // binary glTF 2.0, one self-contained file
    Gltf,  // glTF 2.0 JSON plus "<stem>.bin" beside it
    Obj,   // Wavefront OBJ plus "<stem>.mtl" beside it
};

std::string_view toString(MeshFormat format);  // "glb", "gltf", "obj"

// From a file name's extension (case-insensitive); nullopt for any other extension.
std::optional<MeshFormat> meshFormatFromPath(const std::string& path);

struct MeshExportOptions {
    std::vector<std::string> floors;  // ids of the floors to write; empty: every floor
};

// The files exportMesh writes for `path` (the main file first, then the ones it refers to).
std::vector<std::string> meshExportFiles(MeshFormat format, const std::string& path);

// Returns false and sets `error` (naming the element, floor or path at fault) when the mesh
// cannot be written: an unknown floor in the filter or in a part, a triangle index out of range,
// a non-finite vertex, nothing to write, or a file that cannot be written. Never throws.
bool exportMesh(const BuildingMesh& mesh, const Building& building, MeshFormat format,
                const std::string& path, const MeshExportOptions& options = {},
                std::string* error = nullptr);

}  // namespace libfloor
