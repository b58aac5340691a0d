// SPDX-License-Identifier: Apache-2.0
#pragma once

// Routes on the navigation mesh (thesis 3.6.3): A* over convex polygons merged from the
// triangles at set-up finds a corridor, A* over the corridor's triangles the channel, crossing
// shared edges (portals), across floors on stairs, ramps and escalators (shared edges) and
// elevators (links between the cabin triangles of their stops); then string pulling (the funnel
// algorithm) over the channel, with every portal shrunk by a clearance at its wall ends so that
// the path keeps off walls and corners. Costs are travel times: walking speed on floors, slower on stairs, riding
// speed on escalators, waiting plus ride time in elevators.
//
// The router works on a NavMeshView plus the element table (what each NavTriangle::element is),
// so it runs on a MapBundle as well as on a mesh built with libfloor in a test. It owns only
// small per-triangle tables; the mesh arrays must outlive it. route() is const and thread-safe.

#include <libfloor_rt/map_bundle.hpp>
#include <libfloor_rt/nav_mesh.hpp>
#include <libfloor_rt/nav_mesh_locator.hpp>
#include <libfloor_rt/nav_surface_class.hpp>
#include <libfloor_rt/routing/route_profile.hpp>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace libfloor::rt {

// Escalators run one way; stairs, ramps and elevators both ways.
enum class TravelDirection : std::uint8_t {
    Both = 0,
    UpOnly = 1,    // from the lower floor to the upper floor
    DownOnly = 2,
};

namespace detail {
struct SearchGraph;
}

// Everything the router reads about a building besides the mesh arrays.
struct RoutingMap {
    NavMeshView mesh;
    std::vector<NavElement> elements;         // index = NavTriangle::element
    std::vector<std::string> floorNames;      // index = floor index; for messages ("floor 2" when empty)
    std::vector<TravelDirection> directions;  // per element; empty or short: Both
};

// Which way an element may be travelled (one-way escalators; everything else both ways).
TravelDirection travelDirectionOf(const NavElement& element) noexcept;

// The routing map of an opened bundle (mesh viewed in place, elements and floor names copied).
RoutingMap routingMapOf(const MapBundle& bundle);

// What A* searches for the channel of triangles the path is pulled through.
enum class RouteSearchGraph : std::uint8_t {
    // Convex polygons merged from the triangles at set-up (routing/search_graph.hpp), under a
    // third of the nodes, for the corridor; then the triangles inside it for the channel.
    ConvexPolygons = 0,
    // All triangles, the former search; kept for benchmarks/routing to compare with.
    Triangles = 1,
};

// Speeds and times; defaults from the thesis where it has them (1.4 m/s walking, L4624;
// about 0.55 m/s on stairs, L5897), the rest are common planning values.
struct RouterSettings {
    double walkingSpeed = 1.4;         // m/s on floors, doors, landings, outdoors
    double stairSpeed = 0.55;          // m/s along the slope of a stair
    double rampSpeed = 1.1;            // m/s along a ramp
    double escalatorSpeed = 0.5;       // m/s standing on an escalator
    double wheelchairSpeed = 1.0;      // m/s everywhere for the step-free profile
    double elevatorWaitTime = 30.0;    // s, mean wait for the cabin
    double elevatorSpeed = 1.0;        // m/s vertical
    double elevatorStopTime = 8.0;     // s, doors and acceleration per ride
    double clearance = 0.2;            // m kept from walls and corners on top of the mesh's own erosion
    double snapDistance = 1.5;         // m, how far an endpoint may be off the mesh and still be used
    RouteSearchGraph searchGraph = RouteSearchGraph::ConvexPolygons;
};

// Where a route starts or ends: a point on a floor. z is optional; without it the point is put
// on the floor's walking surface (or the stair above it that is nearest in height).
struct RouteEndpoint {
    double x = 0.0;
    double y = 0.0;
    int floor = 0;               // index into the floor table
    std::optional<double> z;     // absolute height, when known (e.g. a particle's position)
};

struct RouteQuery {
    RouteEndpoint from;
    RouteEndpoint to;
    RouteProfile profile = RouteProfile::Default;
    std::vector<std::string> closedElements;  // element ids out of service for this query
    bool allowRestricted = false;             // staff: may pass restricted areas
};

enum class RouteStatus : std::uint8_t {
    Ok = 0,
    StartOffMesh,         // no walkable ground within snapDistance of the start
    DestinationOffMesh,
    StartExcluded,        // the start lies in an area the profile or a closure excludes
    DestinationExcluded,
    NoRoute,              // no connection under the profile and closures (message says why)
    BadQuery,             // unknown floor, unknown closed element, non-finite coordinates
};
std::string_view toString(RouteStatus status) noexcept;

// How a stretch of the route is travelled.
enum class RouteMove : std::uint8_t {
    Walk = 0,
    Door = 1,       // through a door opening
    Stairs = 2,
    Escalator = 3,
    Ramp = 4,
    Elevator = 5,   // riding: consecutive points at the same x, y on two floors
};
std::string_view toString(RouteMove move) noexcept;

struct RoutePoint {
    double x = 0.0;
    double y = 0.0;
    double z = 0.0;                 // absolute, metres
    std::uint16_t floor = 0;        // stairs: their lower floor, like NavTriangle::floor
    std::uint32_t triangle = 0;     // the mesh triangle under the point
    // The stretch from this point to the next one (the last point: Walk).
    RouteMove move = RouteMove::Walk;
    std::uint32_t element = 0;      // the element that stretch is on (stair, door, elevator...)
};

struct RouteResult {
    RouteStatus status = RouteStatus::BadQuery;
    std::string message;            // why there is no route; empty when Ok
    std::vector<RoutePoint> points; // start first, destination last; at least 2 when Ok
    double length = 0.0;            // metres along the path in 3D (elevator rides not counted)
    double time = 0.0;              // seconds, with the profile's speeds and elevator times
    bool ok() const noexcept { return status == RouteStatus::Ok; }
};

class Router {
public:
    explicit Router(RoutingMap map, RouterSettings settings = {});
    // Views the bundle's mesh in place: the bundle must outlive the router.
    static Router fromBundle(const MapBundle& bundle, RouterSettings settings = {});

    RouteResult route(const RouteQuery& query) const;

    const RoutingMap& map() const noexcept { return m_map; }
    // Non-empty when the mesh given was inconsistent (an index outside its array): the router
    // then routes on an empty mesh and every query reports this.
    const std::string& mapError() const noexcept { return m_mapError; }
    const RouterSettings& settings() const noexcept { return m_settings; }
    const NavMeshLocator& locator() const noexcept { return m_locator; }

    // Element index of an id, or -1.
    std::int64_t elementIndex(std::string_view id) const noexcept;
    // "floor 'U'" style label of a floor index for messages.
    std::string floorLabel(int floor) const;

    // ---- building blocks shared with the destination field and the instructions

    // The triangle under an endpoint (snapped onto the mesh within snapDistance), or nullopt.
    std::optional<NavLocation> locateEndpoint(const RouteEndpoint& endpoint) const;
    // Which triangles a query may use (closures resolved); `error` names an unknown id.
    std::vector<bool> allowedTriangles(const RouteQuery& query, std::string& error) const;
    // Seconds to travel `metres` (3D) on a triangle under a profile.
    double travelTime(std::uint32_t triangle, double metres, RouteProfile profile) const noexcept;
    // Seconds for an elevator ride between two stops (waiting included).
    double elevatorTime(std::uint32_t fromStop, std::uint32_t toStop) const noexcept;
    // Mean height of a floor's walking surface (from its Floor/Door triangles).
    double floorElevation(int floor) const noexcept;
    // A lower bound of the seconds needed to climb or descend `rise` metres under a profile:
    // on the steepest slope of the mesh at its speed, or by elevator with its fixed times (A*'s
    // heuristic for routes across floors).
    double verticalTimeBound(double rise, RouteProfile profile) const noexcept;
    // A sharper lower bound of the seconds for a way of at least `horizontal` metres seen from
    // above and `rise` metres up or down, under a profile: every way of moving (walking, a stair
    // at up to its steepest slope, an escalator, a ramp, an elevator ride) covers ground and
    // height at rates that bound what a second can buy of both together (linear programming
    // duality), and a way that rides an elevator waits at least once. Consistent for A*: a step
    // never costs less than the bound drops by.
    double travelTimeBound(double horizontal, double rise, RouteProfile profile) const noexcept;

    struct ElevatorLink {
        std::uint32_t toTriangle;   // the anchor triangle of the other stop
        std::uint32_t fromStop;
        std::uint32_t toStop;
    };
    // Links out of an anchor cabin triangle (empty for any other triangle).
    const std::vector<ElevatorLink>& elevatorLinks(std::uint32_t triangle) const noexcept;
    // The point in a stop's anchor triangle where rides start and end.
    NavLocation stopAnchor(std::uint32_t stop) const noexcept;
    // Whether any element is one-way (escalators with a direction).
    bool hasOneWayElements() const noexcept { return m_hasOneWay; }
    // Vertices on the mesh boundary (touching an edge without neighbour): corners to keep clear of.
    bool isBoundaryVertex(std::uint32_t vertex) const noexcept { return m_boundaryVertex[vertex]; }
    // The convex polygons A* searches (set up only with RouteSearchGraph::ConvexPolygons).
    const detail::SearchGraph& searchGraph() const noexcept { return *m_searchGraph; }
    std::size_t searchPolygonCount() const noexcept;

private:
    std::string m_mapError;  // declared before m_map: set while m_map is checked
    RoutingMap m_map;
    RouterSettings m_settings;
    NavMeshLocator m_locator;
    std::vector<bool> m_boundaryVertex;
    std::vector<double> m_floorElevation;
    bool m_hasOneWay = false;
    double m_stairSlopeSine = 0.0;      // steepest stair or landing triangle, sin of its slope
    double m_escalatorSlopeSine = 0.0;
    double m_rampSlopeSine = 0.0;
    std::vector<std::vector<ElevatorLink>> m_links;  // per triangle (most empty)
    // Usable triangles per profile without closures: [profile][allowRestricted].
    std::vector<bool> m_usable[3][2];
    std::vector<NavLocation> m_stopAnchor;           // per elevator stop
    // travelTimeBound per profile: seconds per metre seen from above and per metre of height,
    // without an elevator ride and with one (plus its fixed time).
    struct TimeBound {
        double perMetre = 0.0, perRise = 0.0, perRiseRiding = 0.0, rideFixed = 0.0;
        bool elevators = false;
    };
    TimeBound m_timeBound[3];
    TimeBound timeBoundOf(RouteProfile profile, double maxRideRise) const noexcept;
    std::shared_ptr<const detail::SearchGraph> m_searchGraph;  // shared by copies of the router
};

}  // namespace libfloor::rt
