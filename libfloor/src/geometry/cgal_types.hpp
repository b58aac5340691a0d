// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The one place that names CGAL types. Only the .cpp files that really need CGAL include it
// (each such file costs about 20 s to compile), and nothing of CGAL reaches a public header.

#include <libfloor/model/vec.hpp>

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_with_holes_2.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <cstdint>
#include <climits>

namespace libfloor::detail {

// Inexact constructions, exact predicates: orientation tests and triangulation.
using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
// Exact constructions: Boolean operations, whose intersection points must be exact to stay robust.
using Epeck = CGAL::Exact_predicates_exact_constructions_kernel;

using ExactPoint = Epeck::Point_2;
using ExactPolygon = CGAL::Polygon_2<Epeck>;
using ExactPolygonWithHoles = CGAL::Polygon_with_holes_2<Epeck>;

using InexactPoint = Epick::Point_2;
using InexactPolygon = CGAL::Polygon_2<Epick>;

// Constrained Delaunay triangulation whose vertices remember their index in the caller's list.
struct CdtVertexInfo {
    std::uint32_t index = UINT32_MAX;  // UINT32_MAX: created by the triangulation itself
};
// Faces remember which side of the boundary they are on and which constraint-bounded component
// they belong to, found by walking the triangulation (exact, unlike testing a rounded centroid).
struct CdtFaceInfo {
    int parity = -1;  // -1: not visited yet; 0 outside, 1 inside
    std::uint32_t component = UINT32_MAX;
};
using CdtVertexBase = CGAL::Triangulation_vertex_base_with_info_2<CdtVertexInfo, Epick>;
using CdtFaceBase = CGAL::Triangulation_face_base_with_info_2<CdtFaceInfo, Epick, CGAL::Constrained_triangulation_face_base_2<Epick>>;
using CdtDataStructure = CGAL::Triangulation_data_structure_2<CdtVertexBase, CdtFaceBase>;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<Epick, CdtDataStructure, CGAL::Exact_predicates_tag>;

inline ExactPoint toExact(Vec2 p) { return {p.x, p.y}; }
inline InexactPoint toInexact(Vec2 p) { return {p.x, p.y}; }

}  // namespace libfloor::detail
