// SPDX-License-Identifier: Apache-2.0
#pragma once

// A map bundle opened for the localizer: the container checked by BundleReader, then every chunk
// the runtime knows decoded or viewed in place. Large arrays (mesh, grid, predictions) stay in
// the caller's bytes; small tables (floors, ids, access points, places) are copied into plain
// structs once at open. The bytes must outlive the MapBundle.
//
// Chunk ids and their payload layouts are documented in docs/bundle-format.md; the writer is
// libfloor/bundle (libfloor::buildMapBundle, libfloor/bundle/map_build.hpp).

#include <libfloor_rt/bundle_reader.hpp>
#include <libfloor_rt/nav_grid.hpp>
#include <libfloor_rt/nav_mesh.hpp>
#include <libfloor_rt/status.hpp>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace libfloor::rt {

inline constexpr std::uint32_t kChunkMetadata = fourcc("META");     // building, floors, georeference, build parameters
inline constexpr std::uint32_t kChunkDisplay = fourcc("DISP");      // 2D display geometry per floor
inline constexpr std::uint32_t kChunkNavMesh = fourcc("NMSH");      // navigation mesh + element table
inline constexpr std::uint32_t kChunkNavGrid = fourcc("NGRD");      // navigation grid (nav_grid.hpp layout)
inline constexpr std::uint32_t kChunkAccessPoints = fourcc("APTB"); // access points, BSSIDs, model parameters
inline constexpr std::uint32_t kChunkWifiMesh = fourcc("WPMV");     // predictions at navigation-mesh vertices
inline constexpr std::uint32_t kChunkWifiGrid = fourcc("WPGV");     // predictions at navigation-grid vertices
inline constexpr std::uint32_t kChunkWifiSigmaMesh = fourcc("WSMV");  // optional: σ of the predictions at mesh vertices
inline constexpr std::uint32_t kChunkWifiSigmaGrid = fourcc("WSGV");  // optional: σ of the predictions at grid vertices
inline constexpr std::uint32_t kChunkBeacons = fourcc("BCNS");      // BLE beacons
inline constexpr std::uint32_t kChunkPlaces = fourcc("PLCS");       // rooms and points of interest
inline constexpr std::uint32_t kChunkModel3d = fourcc("GLB3");      // optional: the 3D model as binary glTF

struct BundleFloor {
    std::string id;
    std::string name;
    double elevation = 0.0;  // absolute height of the walking surface, metres
    double height = 0.0;     // storey height, metres
};

struct BundleGeoOrigin {
    double latitude = 0.0;   // degrees, WGS 84, of the building frame's origin
    double longitude = 0.0;
    double rotationDeg = 0.0;  // angle from the frame's x axis to east, counter-clockwise
    double altitude = 0.0;  // metres above sea level of the frame's z = 0
    // Informative: the building-frame point the source file's georeference was given at
    // (latitude/longitude above are already moved from there to the frame's origin).
    double localX = 0.0, localY = 0.0, localZ = 0.0;
};

struct BundleMetadata {
    std::string buildingId;
    std::string buildingName;
    double northAngleDeg = 0.0;   // from the plan's x axis to north, counter-clockwise
    double groundAltitude = 0.0;  // metres above sea level of elevation 0
    std::optional<BundleGeoOrigin> geoOrigin;
    std::vector<BundleFloor> floors;  // index = floor index everywhere in the bundle
    // The options the bundle was built with ("grid-spacing" -> "0.25", "wifi-model" -> "ldcw", ...),
    // sorted by key; informative, for `info` and reproducibility.
    std::vector<std::pair<std::string, std::string>> buildParameters;
};

// What a navigation-mesh element index (NavTriangle::element) refers to.
enum class NavElementKind : std::uint8_t {
    Floor = 0,      // a floor polygon
    Room = 1,
    Door = 2,
    Stair = 3,
    Escalator = 4,
    Ramp = 5,
    Elevator = 6,
    Outdoor = 7,
    Other = 255,
};

struct NavElement {
    std::string id;          // the source element's id
    NavElementKind kind = NavElementKind::Other;
    float doorWidth = 0.0f;  // doors: clear width in metres; 0 otherwise
    bool restricted = false; // staff only / not public
    // Escalators that run one way: 1 = only from the lower to the upper floor, 2 = only down;
    // 0 = both ways (stairs, ramps, reversible escalators, everything else).
    std::uint8_t oneWay = 0;
};

// 2D display geometry of one floor, for drawing the plan under the estimate and for the
// simulator's wall crossings. Coordinates in the building frame, metres.
struct DisplayWall {
    std::uint16_t floor = 0;
    float x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // centre line
    float thickness = 0.0f;
    std::uint8_t material = 0;  // libfloor WallMaterial order: concrete, brick, drywall, wood, glass,
                                // metallized-glass, metal, unknown
    std::uint8_t kind = 0;      // 0 wall, 1 railing/low wall, 2 glass partition (libfloor WallKind order)
};
struct DisplayOpening {  // doors and windows, as the gap they cut into their wall
    std::uint16_t floor = 0;
    bool isDoor = true;
    float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    std::string id;
};
struct DisplayPolygon {  // floor outlines (outdoor flag), holes, stair outlines
    std::uint16_t floor = 0;
    std::uint8_t role = 0;  // 0 floor area, 1 removed area (hole), 2 outdoor area, 3 stair/escalator/ramp, 4 elevator
    std::vector<std::pair<float, float>> points;
};

struct BundleDisplay {
    std::vector<DisplayPolygon> polygons;
    std::vector<DisplayWall> walls;
    std::vector<DisplayOpening> openings;
};

// One access point (merged over its virtual BSSIDs) and the parameters of the model its
// predictions were made with. The localizer uses the predictions; the parameters are for
// display, for re-prediction off the stored points, and for the walk simulator.
struct BundleAccessPoint {
    std::string id;
    std::vector<std::string> bssids;  // lower-case "aa:bb:cc:dd:ee:ff"
    std::string model;                // "ld", "ldcw", ...; empty when the AP has no fitted model
    bool hasPosition = false;
    bool positionEstimated = false;    // the position is the fit's estimate: the source gave none
    double x = 0.0, y = 0.0, z = 0.0;  // absolute, metres
    std::uint16_t floor = 0;
    double txPower = -40.0;            // P0, dBm at 1 m
    double exponent = 2.0;             // path-loss exponent
    double floorAttenuation = 0.0;     // dB per floor/ceiling crossed
    float wallAttenuation[8] = {};     // dB per wall crossed, by DisplayWall::material
    float doorAttenuation = 0.0f;      // dB per closed door crossed
};

// Quantized predictions at a set of points (mesh vertices or grid vertices), compressed sparse
// rows: point p's stored values are accessPoint[pointStart[p] .. pointStart[p+1]) (ascending AP
// index) with rssi[] in dBm; an AP not stored at a point reads as absentAt(p): `threshold`, or
// where the build kept only the point's strongest values to fit its byte budget, the mean of
// those it left out.
struct WifiPredictionView {
    std::int8_t threshold = -100;
    std::uint32_t pointCount = 0;
    std::uint32_t accessPointCount = 0;
    std::span<const std::uint32_t> pointStart;  // pointCount + 1
    std::span<const std::uint16_t> accessPoint; // AP index per stored value
    std::span<const std::int8_t> rssi;
    std::span<const std::int8_t> absent;        // per point, ≥ threshold; empty: every point reads `threshold`
    float height = 0.0f;  // metres above the walking surface (vertex z) the model was evaluated at
    // How the chunk stored the values: 0 one int8 each (layout version 1), else the level step
    // in dB of the compact rows (version 2, libfloor_rt/prediction_rows.hpp).
    std::uint8_t stepDb = 0;
    // Owns the arrays above when they were decoded at open (layout version 2) rather than viewed
    // in the bundle's bytes; copies of the view share it.
    std::shared_ptr<const void> storage;
    // The standard deviation of a reading around the stored value, per point, shared by the
    // access points (WSMV/WSGV, written when the build krigged survey data into the map: small
    // near the survey, larger away from it). Codes in steps of `sigmaStep` dB; empty when the
    // bundle has none.
    std::span<const std::uint8_t> sigma;
    float sigmaStep = 0.0f;

    // dBm of AP `ap` at point `p` (absentAt(p) when not stored). O(log k) in the APs stored at p.
    double at(std::uint32_t p, std::uint32_t ap) const noexcept;
    // What an access point not stored at point `p` reads as.
    double absentAt(std::uint32_t p) const noexcept { return p < absent.size() ? absent[p] : threshold; }
    // σ in dB at point `p`; 0 when the bundle has none (or p is out of range).
    double sigmaAt(std::uint32_t p) const noexcept;
};

struct BundleBeacon {
    std::string id;
    std::string uuid;
    int major = -1, minor = -1;  // -1: not set
    std::string mac;             // lower-case, may be empty
    double x = 0.0, y = 0.0, z = 0.0;
    std::uint16_t floor = 0;
    double txPower = -59.0;      // RSSI at 1 m
    double exponent = 2.0;
};

struct BundlePlace {
    std::string id;
    std::string name;
    bool isRoom = true;     // false: point of interest
    std::string category;   // room kind or POI category, may be empty
    std::uint16_t floor = 0;
    double x = 0.0, y = 0.0, z = 0.0;  // rooms: a point inside the room (label point)
    std::vector<std::pair<float, float>> outline;  // rooms only
    bool walkable = true;
    bool restricted = false;
};

class MapBundle {
public:
    // Checks the container and decodes every known chunk; META and NMSH are required
    // (Status::MissingChunk otherwise). `detail` names the chunk and what is wrong.
    Status open(std::span<const std::byte> bytes) noexcept;
    const std::string& detail() const noexcept { return m_detail; }

    const BundleReader& container() const noexcept { return m_reader; }
    const BundleMetadata& metadata() const noexcept { return m_metadata; }
    const BundleDisplay& display() const noexcept { return m_display; }

    const NavMeshView& navMesh() const noexcept { return m_navMesh; }
    const std::vector<NavElement>& navElements() const noexcept { return m_navElements; }  // index = NavTriangle::element

    bool hasNavGrid() const noexcept { return m_hasNavGrid; }
    const NavGridView& navGrid() const noexcept { return m_navGrid; }

    const std::vector<BundleAccessPoint>& accessPoints() const noexcept { return m_accessPoints; }
    // Predictions at navigation-mesh vertices (pointCount == navMesh().vertices.size()) and at
    // grid vertices; pointCount 0 when the bundle has none.
    const WifiPredictionView& meshPredictions() const noexcept { return m_meshPredictions; }
    const WifiPredictionView& gridPredictions() const noexcept { return m_gridPredictions; }

    const std::vector<BundleBeacon>& beacons() const noexcept { return m_beacons; }
    const std::vector<BundlePlace>& places() const noexcept { return m_places; }
    std::span<const std::byte> model3d() const noexcept { return m_model3d; }  // empty when absent

    // Floor index by id or name, or -1.
    int floorIndex(std::string_view idOrName) const noexcept;

private:
    BundleReader m_reader;
    std::string m_detail;
    BundleMetadata m_metadata;
    BundleDisplay m_display;
    NavMeshView m_navMesh;
    std::vector<NavElement> m_navElements;
    bool m_hasNavGrid = false;
    NavGridView m_navGrid;
    std::vector<BundleAccessPoint> m_accessPoints;
    WifiPredictionView m_meshPredictions;
    WifiPredictionView m_gridPredictions;
    std::vector<BundleBeacon> m_beacons;
    std::vector<BundlePlace> m_places;
    std::span<const std::byte> m_model3d;
};

}  // namespace libfloor::rt
