// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The building model: everything a floorplan source file holds, as plain value types.
//
// Conventions (docs/floorplan-format.md is the user-facing description):
// - Lengths in metres, angles in degrees, times in milliseconds, signal strengths in dBm.
// - 2D coordinates are in the building frame, shared by all floors. A floor-local height (the z
//   of an access point, a beacon, a reference measurement) is measured from that floor's
//   elevation; stair points are measured from the elevation of the stair's lower floor.
// - Every element has an id that is unique in the whole building and stable across edits and
//   save/load round trips. Ids are chosen by the author (or the editor) and never renumbered.
// - Containers keep the author's order; saving writes them in that order, so files diff well.

#include <libfloor/model/vec.hpp>

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace libfloor {

// ---------------------------------------------------------------- access and semantics

// Access information shared by rooms, doors, points of interest, stairs and elevators.
struct Access {
    bool wheelchair = true;   // usable in a wheelchair (step-free routing)
    bool restricted = false;  // staff only / security area: kept out of public routes
    friend bool operator==(const Access&, const Access&) = default;
};

// ---------------------------------------------------------------- floors and their polygons

enum class PolygonRole {
    Add,     // adds walkable/slab area
    Remove,  // cut out of the added area: stairwells, shafts, atria
};

struct FloorPolygon {
    std::string id;
    std::string name;
    PolygonRole role = PolygonRole::Add;
    bool outdoor = false;         // terraces, courtyards: GPS may be trusted there
    std::vector<Vec2> points;     // simple polygon, either orientation, not closed (no repeat)
    friend bool operator==(const FloorPolygon&, const FloorPolygon&) = default;
};

// ---------------------------------------------------------------- walls, doors, windows

enum class WallMaterial {
    Concrete,
    Brick,
    Drywall,
    Wood,
    Glass,
    MetallizedGlass,
    Metal,
    Unknown,
};

enum class WallKind {
    Wall,       // floor to ceiling (or to the wall's height)
    Partition,  // a low or partial-height divider
    Handrail,   // blocks walking, barely blocks signals
    Pillar,     // a free-standing column drawn as a short thick wall
};

// What a wall does at an endpoint it shares with other walls (thesis 5.1, Fig. 5.1d: the
// text leaves open which wall should run through, so the author decides).
enum class WallJoin {
    Miter,    // both walls are cut along the bisector: one shared edge, inner and outer corner
    Through,  // this wall runs through to the other wall's outer face
    Butt,     // this wall stops at the other wall's inner face
};

enum class DoorKind {
    Swing,
    DoubleSwing,
    Sliding,
    Revolving,
    Opening,  // an opening without a leaf
};

struct Door {
    std::string id;
    std::string name;
    DoorKind kind = DoorKind::Swing;
    double offset = 0.0;   // from the wall's start point to the near edge of the opening, along the wall
    double width = 0.9;
    double height = 2.1;
    bool hingeAtEnd = false;   // swing doors: hinge on the edge further from the wall's start
    bool opensLeft = true;     // swing doors: leaf opens to the left of start→end
    Access access;
    friend bool operator==(const Door&, const Door&) = default;
};

struct Window {
    std::string id;
    double offset = 0.0;  // from the wall's start point to the near edge, along the wall
    double width = 1.2;
    double sill = 0.9;    // above the floor
    double height = 1.2;  // of the opening
    WallMaterial material = WallMaterial::Glass;
    friend bool operator==(const Window&, const Window&) = default;
};

struct Wall {
    std::string id;
    Vec2 start;
    Vec2 end;
    double thickness = 0.2;
    std::optional<double> height;  // unset: the floor's height
    WallMaterial material = WallMaterial::Concrete;
    WallKind kind = WallKind::Wall;
    WallJoin joinAtStart = WallJoin::Miter;
    WallJoin joinAtEnd = WallJoin::Miter;
    std::vector<Door> doors;
    std::vector<Window> windows;
    friend bool operator==(const Wall&, const Wall&) = default;
};

// ---------------------------------------------------------------- rooms and points of interest

struct Room {
    std::string id;
    std::string name;
    std::string category;        // free text: "office", "shop", "toilet", ...
    std::vector<Vec2> points;    // simple polygon
    bool walkable = true;        // false: an obstacle for the navigation mesh (shops seen from the mall)
    Access access;
    friend bool operator==(const Room&, const Room&) = default;
};

struct PointOfInterest {
    std::string id;
    std::string name;
    std::string category;
    Vec2 position;
    Access access;
    friend bool operator==(const PointOfInterest&, const PointOfInterest&) = default;
};

// ---------------------------------------------------------------- backgrounds

// A raster or PDF page under a floor's drawing, placed in the building frame.
struct FloorBackground {
    std::string path;          // relative to the floorplan file
    int page = 0;              // PDF page (0-based); ignored for images
    Vec2 position;             // building-frame position of the image's bottom-left corner
    double width = 0.0;        // metric extent of the whole image
    double height = 0.0;
    double rotationDeg = 0.0;  // counter-clockwise about `position`
    double opacity = 0.5;
    bool locked = true;
    bool visible = true;
    friend bool operator==(const FloorBackground&, const FloorBackground&) = default;
};

// ---------------------------------------------------------------- floors

struct Floor {
    std::string id;
    std::string name;
    double elevation = 0.0;      // of the walking surface, relative to the main entrance level
    double height = 3.0;         // floor to floor; the default wall height
    double slabThickness = 0.2;  // of the slab below this floor's walking surface
    std::vector<FloorPolygon> polygons;
    std::vector<Wall> walls;
    std::vector<Room> rooms;
    std::vector<PointOfInterest> pois;
    std::optional<FloorBackground> background;
    friend bool operator==(const Floor&, const Floor&) = default;
};

// ---------------------------------------------------------------- vertical connections

enum class StairKind {
    Stair,
    Escalator,
    Ramp,  // a sloped surface without treads (step-free)
};

enum class EscalatorDirection {
    Up,          // moves from the lower floor to the upper floor
    Down,
    Reversible,  // direction changes during the day: both ways for routing
};

// One quad of a stair (thesis 5.1, Fig. 5.3): a centre line between two 3D points and a width.
// z is measured from the elevation of the stair's lower floor.
struct StairQuad {
    Vec3 start;
    Vec3 end;
    double width = 1.2;
    friend bool operator==(const StairQuad&, const StairQuad&) = default;
};

struct Stair {
    std::string id;
    std::string name;
    StairKind kind = StairKind::Stair;
    std::string lowerFloor;
    std::string upperFloor;
    std::vector<StairQuad> quads;  // chained: each quad starts where the previous one ends
    double treadDepth = 0.3;       // horizontal depth of one tread; the step length on the stair
    EscalatorDirection direction = EscalatorDirection::Up;  // escalators only
    Access access{.wheelchair = false, .restricted = false};
    friend bool operator==(const Stair&, const Stair&) = default;
};

struct Elevator {
    std::string id;
    std::string name;
    std::vector<Vec2> shaft;                // simple polygon, the same on every floor served
    std::vector<std::string> floors;        // ids of the floors it stops at
    Access access;
    friend bool operator==(const Elevator&, const Elevator&) = default;
};

// ---------------------------------------------------------------- radio

// Fitted or hand-entered propagation parameters of one access point for one model kind
// (thesis 2.7). Which fields matter depends on the model; unused ones stay at their defaults.
struct WifiModelParams {
    std::string model;                 // "ld", "eld", "ldc", "ldcw", ... (see wifi models)
    std::optional<Vec3> position;      // estimated transmitter position (z floor-local)
    std::string floor;                 // floor of the estimated position
    double txPower = -40.0;            // P0: RSSI at 1 m, dBm
    double exponent = 2.0;             // path-loss exponent
    double floorAttenuation = 0.0;     // dB per floor/ceiling crossed
    std::map<std::string, double> wallAttenuation;  // dB per wall crossed, by material name
    std::map<std::string, double> perFloorOffset;   // regional variants: dB added per floor id
    double rmse = 0.0;                 // on the references it was fitted to
    int observations = 0;              // how many readings it was fitted to
    std::string region;                // regional variants: the floor id this set applies to; "" = everywhere
    friend bool operator==(const WifiModelParams&, const WifiModelParams&) = default;
};

struct AccessPoint {
    std::string id;
    std::string name;
    std::vector<std::string> bssids;  // lower-case "aa:bb:cc:dd:ee:ff"; virtual APs of one radio
    std::string floor;                // empty while the position is unknown
    std::optional<Vec3> position;     // known position (z floor-local); unset: to be estimated
    std::vector<WifiModelParams> models;
    // Suggested by deployment planning (mapcompiler plan), not yet installed: may lack BSSIDs.
    bool proposed = false;
    friend bool operator==(const AccessPoint&, const AccessPoint&) = default;
};

struct Beacon {
    std::string id;
    std::string name;
    std::string uuid;                 // iBeacon proximity UUID, lower case with dashes; may be empty
    std::optional<int> major;
    std::optional<int> minor;
    std::string mac;                  // lower-case MAC; may be empty when uuid/major/minor is given
    std::string floor;
    Vec3 position;                    // z floor-local
    double txPower = -59.0;           // RSSI at 1 m, dBm
    // Suggested by deployment planning, not yet installed: may lack uuid/major/minor and mac.
    bool proposed = false;
    friend bool operator==(const Beacon&, const Beacon&) = default;
};

// ---------------------------------------------------------------- measurements

struct WifiReading {
    std::string bssid;
    double rssi = 0.0;        // dBm
    int frequency = 0;        // MHz, 0 when unknown
    friend bool operator==(const WifiReading&, const WifiReading&) = default;
};

struct WifiScan {
    std::int64_t timeMs = 0;
    std::vector<WifiReading> readings;
    friend bool operator==(const WifiScan&, const WifiScan&) = default;
};

// A static reference measurement: the scans seen while standing at one known place.
struct ReferenceMeasurement {
    std::string id;
    std::string floor;
    Vec3 position;                    // z floor-local (the phone's height)
    std::optional<std::int64_t> timeMs;
    std::vector<WifiScan> scans;
    friend bool operator==(const ReferenceMeasurement&, const ReferenceMeasurement&) = default;
};

struct Waypoint {
    std::int64_t timeMs = 0;
    Vec2 position;
    friend bool operator==(const Waypoint&, const Waypoint&) = default;
};

// A survey walk (thesis outlook item 7): waypoints with times, and the scans made between
// them; the position of each scan is interpolated in time (see references.hpp).
struct ReferenceWalk {
    std::string id;
    std::string name;
    std::string floor;
    double phoneHeight = 1.2;         // floor-local z of the phone during the walk
    std::vector<Waypoint> waypoints;  // ascending time
    std::vector<WifiScan> scans;      // ascending time
    friend bool operator==(const ReferenceWalk&, const ReferenceWalk&) = default;
};

// A surveyed point for scoring evaluation walks.
struct GroundTruthPoint {
    std::string id;
    std::string floor;
    Vec3 position;  // z floor-local
    friend bool operator==(const GroundTruthPoint&, const GroundTruthPoint&) = default;
};

// ---------------------------------------------------------------- georeference

// One known correspondence between WGS-84 and the building frame.
struct GeoCorrespondence {
    double latitude = 0.0;
    double longitude = 0.0;
    double altitude = 0.0;  // metres above sea level
    Vec3 local;             // building frame
    friend bool operator==(const GeoCorrespondence&, const GeoCorrespondence&) = default;
};

// Origin plus rotation (thesis eq. 2.1: ref lon/lat/alt ↔ ref x/y/z and a rotation).
struct GeoOrigin {
    double latitude = 0.0;
    double longitude = 0.0;
    double altitude = 0.0;
    Vec3 local;               // the building-frame point that sits at (latitude, longitude, altitude)
    double rotationDeg = 0.0; // counter-clockwise angle from geographic east to the plan's x axis
    friend bool operator==(const GeoOrigin&, const GeoOrigin&) = default;
};

// Either an origin with rotation, or two or more correspondences (or neither: not placed).
struct Georeference {
    std::optional<GeoOrigin> origin;
    std::vector<GeoCorrespondence> correspondences;
    friend bool operator==(const Georeference&, const Georeference&) = default;
};

// ---------------------------------------------------------------- building

struct Building {
    std::string id;
    std::string name;
    Georeference georeference;
    double northAngleDeg = 0.0;     // Θbldg: angle from the plan's x axis to magnetic/geographic north, CCW
    double groundAltitude = 0.0;    // h_bldg: altitude of elevation 0 above mean sea level, metres
    std::vector<Floor> floors;
    std::vector<Stair> stairs;      // stairs, escalators and ramps
    std::vector<Elevator> elevators;
    std::vector<AccessPoint> accessPoints;
    std::vector<Beacon> beacons;
    std::vector<ReferenceMeasurement> references;
    std::vector<ReferenceWalk> walks;
    std::vector<GroundTruthPoint> groundTruth;
    friend bool operator==(const Building&, const Building&) = default;
};

// Lookup helpers (linear: buildings have few floors).
const Floor* findFloor(const Building& building, const std::string& floorId);
Floor* findFloor(Building& building, const std::string& floorId);

}  // namespace libfloor
