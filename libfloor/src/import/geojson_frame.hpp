// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// From GeoJSON positions to building-frame metres: the WGS-84 tangent plane (east, north) at
// the centre of the data's lon/lat box, shifted so that the data's south-west corner is (0, 0).
// The orthographic tangent plane is off the ellipsoid's surface distances by about d³/(6R²)
// at a distance d from its centre: 1.4 µm at 700 m, far below a centimetre for any building.

#include "geojson_source.hpp"
#include "vertex_snapping.hpp"

#include <libfloor/model/building.hpp>

#include <functional>
#include <optional>
#include <vector>

namespace libfloor::geojson {

// East/north metres on the plane tangent to the WGS-84 ellipsoid at a point (via ECEF).
class TangentPlane {
public:
    TangentPlane(double longitudeDeg, double latitudeDeg);
    Vec2 eastNorth(Position lonLat) const;

private:
    Vec3 m_origin;  // ECEF
    Vec3 m_east;
    Vec3 m_north;
};

struct Frame {
    std::optional<TangentPlane> plane;  // nullopt: positions are already metres
    Vec2 shift;                         // lon/lat: added after the projection
    Vec2 offset;                        // metres: subtracted first (a far plan's south-west corner)
    double scale = 1.0;                 // metres: then ground metres per unit (1 / a projection's point scale)
    std::optional<GeoOrigin> origin;    // the georeference: the tangent point and its building-frame position

    Vec2 toPlan(Position position) const;  // rounded to the micrometre unless taken as they are
};

// Over every position of every feature with a valid geometry that `counts`. Local metres: the
// identity, or a shift of the south-west corner to (0, 0) when the plan reaches past 10 km.
Frame makeFrame(const std::vector<SourceFeature>& features, bool wgs84,
                const std::function<bool(const SourceFeature&)>& counts);

// How a ring came through: usable, degenerate once near-coincident corners are snapped (a
// warning; the ring is left out), or crossing itself as drawn (an error).
enum class RingOutcome { Usable, Degenerate, Invalid };

// The ring in building-frame metres, its corners snapped; nullopt when it is degenerate or
// crosses itself as drawn (reported against the feature, `outcome` says which).
std::optional<std::vector<Vec2>> planRing(const Ring& ring, const Frame& frame, VertexSnapper& snapper,
                                          const SourceFeature& feature, ImportLog& log, RingOutcome* outcome = nullptr);

// A polygon's rings ([0] the exterior, then the holes) in building-frame metres; degenerate holes
// are left out; nullopt when the exterior is degenerate or any ring crosses itself (reported).
std::optional<std::vector<std::vector<Vec2>>> planPolygon(const Polygon& polygon, const Frame& frame, VertexSnapper& snapper,
                                                          const SourceFeature& feature, ImportLog& log);

std::vector<Vec2> planLine(const std::vector<Position>& points, const Frame& frame);

double signedArea(const std::vector<Vec2>& ring);
Vec2 centroidOf(const std::vector<Vec2>& ring);

}  // namespace libfloor::geojson
