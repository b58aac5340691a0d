// SPDX-License-Identifier: Apache-2.0
#pragma once

// The record layouts inside the map bundle's chunks (docs/bundle-format.md, "Chunks"). Every
// chunk except NGRD and GLB3 is a *sectioned payload*:
//
//   offset 0   uint32 sectionCount, uint32 reserved (zero)
//   offset 8   SectionEntry[sectionCount]                     (16 bytes each)
//   then       the sections, each starting on a multiple of 8 bytes, zero padded between
//
// A section is an array of `count` fixed-size records of `recordSize` bytes. Arrays the runtime
// uses in place (mesh, predictions) must have exactly the size declared here; small tables that
// are copied at open may have larger records (a newer minor version appends fields; readers skip
// the tail). Strings live in the chunk's last section (recordSize 1) and are referenced by
// StringRef (offset and length into that section, UTF-8, no terminator). Runs of points or
// BSSIDs referenced by (first, count) are consecutive: each starts where the previous one ended.

#include <cstdint>

namespace libfloor::rt {

struct SectionEntry {
    std::uint32_t offset;      // from the start of the payload, a multiple of 8
    std::uint32_t count;       // records
    std::uint32_t recordSize;  // bytes per record
    std::uint32_t reserved;    // zero
};
static_assert(sizeof(SectionEntry) == 16);

struct StringRef {
    std::uint32_t offset;  // into the chunk's string section
    std::uint32_t length;  // bytes
};
static_assert(sizeof(StringRef) == 8);

// The layout version every chunk of this format version carries in its ChunkEntry.
inline constexpr std::uint32_t kChunkLayoutVersion = 1;

// ---------------------------------------------------------------- META
// Sections: 0 building (1 record), 1 floors, 2 build parameters, 3 strings.
struct MetaBuildingRecord {
    StringRef id;
    StringRef name;
    double northAngleDeg;
    double groundAltitude;
    std::uint32_t hasGeoOrigin;  // 0 or 1
    std::uint32_t reserved;
    double latitude;     // of the building frame's origin
    double longitude;
    double altitude;     // of the frame's z = 0
    double localX;       // informative: where the source's georeference point lies in the frame
    double localY;
    double localZ;
    double rotationDeg;  // BundleGeoOrigin::rotationDeg
};
static_assert(sizeof(MetaBuildingRecord) == 96);

struct MetaFloorRecord {
    StringRef id;
    StringRef name;
    double elevation;
    double height;
};
static_assert(sizeof(MetaFloorRecord) == 32);

struct MetaParameterRecord {
    StringRef key;
    StringRef value;
};
static_assert(sizeof(MetaParameterRecord) == 16);

// ---------------------------------------------------------------- DISP
// Sections: 0 polygons, 1 polygon points, 2 walls, 3 openings, 4 strings.
struct DisplayPolygonRecord {
    std::uint16_t floor;
    std::uint8_t role;  // DisplayPolygon::role
    std::uint8_t reserved;
    std::uint32_t firstPoint;
    std::uint32_t pointCount;
};
static_assert(sizeof(DisplayPolygonRecord) == 12);

struct PointRecord {
    float x;
    float y;
};
static_assert(sizeof(PointRecord) == 8);

struct DisplayWallRecord {
    std::uint16_t floor;
    std::uint8_t material;  // DisplayWall::material
    std::uint8_t kind;      // DisplayWall::kind
    float x0, y0, x1, y1;
    float thickness;
};
static_assert(sizeof(DisplayWallRecord) == 24);

struct DisplayOpeningRecord {
    std::uint16_t floor;
    std::uint8_t isDoor;  // 1 door, 0 window
    std::uint8_t reserved;
    float x0, y0, x1, y1;
    StringRef id;
};
static_assert(sizeof(DisplayOpeningRecord) == 28);

// ---------------------------------------------------------------- NMSH
// Sections: 0 header (1 record), 1 NavVertex, 2 NavTriangle, 3 NavElevatorStop,
// 4 cabin triangles (uint32), 5 elements, 6 strings. Sections 1–4 are used in place.
struct NavMeshHeaderRecord {
    std::uint16_t floorCount;
    std::uint16_t reserved0;
    std::uint32_t reserved1;
};
static_assert(sizeof(NavMeshHeaderRecord) == 8);

enum NavElementFlags : std::uint8_t {
    kNavElementRestricted = 1,
    kNavElementUpOnly = 2,    // escalator running from the lower to the upper floor
    kNavElementDownOnly = 4,  // escalator running down
};

struct NavElementRecord {
    StringRef id;
    std::uint8_t kind;   // NavElementKind
    std::uint8_t flags;  // NavElementFlags
    std::uint16_t reserved;
    float doorWidth;
};
static_assert(sizeof(NavElementRecord) == 16);

// ---------------------------------------------------------------- APTB
// Sections: 0 access points, 1 BSSIDs (StringRef each), 2 strings.
struct AccessPointRecord {
    StringRef id;
    StringRef model;
    std::uint32_t firstBssid;
    std::uint32_t bssidCount;
    std::uint16_t floor;
    std::uint8_t hasPosition;
    std::uint8_t positionEstimated;  // 1: fitted, the source gave no position (0 in older bundles)
    std::uint32_t reserved1;
    double x, y, z;
    double txPower;
    double exponent;
    double floorAttenuation;
    float wallAttenuation[8];
    float doorAttenuation;
    std::uint32_t reserved2;
};
static_assert(sizeof(AccessPointRecord) == 120);

// ---------------------------------------------------------------- WPMV, WPGV
// Layout version 1 (bundles of format 1.x, still read): sections 0 header (1 record),
// 1 pointStart (uint32, pointCount + 1), 2 access point index (uint16), 3 rssi (int8), 4 strings.
// Sections 1–3 are used in place.
//
// Layout version 2 (format 2.0): sections 0 header (PredictionRowsHeaderRecord), 1 rowStart
// (uint32, pointCount + 1: byte offsets into section 3), 2 absent (int8 per point: what an access
// point not stored at the point reads as, ≥ threshold), 3 rows (bytes, libfloor_rt/prediction_rows.hpp),
// 4 strings. Decoded once at open into the same arrays as version 1.
inline constexpr std::uint32_t kPredictionLayoutVersion = 2;

struct PredictionRowsHeaderRecord {
    std::int8_t threshold;     // dBm; the weakest value stored
    std::uint8_t stepDb;       // level step, 1…16 dB
    std::uint16_t reserved0;
    std::uint32_t pointCount;
    std::uint32_t accessPointCount;
    float height;              // metres above the walking surface the predictions were made at
    std::uint32_t maxPerPoint; // informative: the cap that fitted the byte budget (0: none, every value ≥ threshold kept)
    std::uint32_t reserved1[3];
};
static_assert(sizeof(PredictionRowsHeaderRecord) == 32);

struct PredictionHeaderRecord {
    std::int8_t threshold;
    std::uint8_t reserved0[3];
    std::uint32_t pointCount;
    std::uint32_t accessPointCount;
    float height;  // metres above the walking surface the predictions were made at
};
static_assert(sizeof(PredictionHeaderRecord) == 16);

// ---------------------------------------------------------------- WSMV, WSGV
// The predictions' standard deviation per point (the survey correction's σ: measurement noise
// plus the map's own uncertainty), one code per point of WPMV (WSMV) or WPGV (WSGV).
// Sections: 0 header (1 record), 1 σ code (uint8, pointCount, in place), 2 strings.
// σ = code × stepDb; codes are 1..255 (0 would be a σ of 0 dB).
struct WifiSigmaHeaderRecord {
    std::uint32_t pointCount;  // must equal the predictions' point count
    float stepDb;              // dB per code, > 0
    float noiseSigmaDb;        // informative: σ_n, the σ at a survey place
    float priorSigmaDb;        // informative: sqrt(σ_n² + σ_f²), the σ far from the survey
    float lengthScaleM;        // informative: the kernel's length scale ℓ
    std::uint32_t reserved[3];
};
static_assert(sizeof(WifiSigmaHeaderRecord) == 32);

// ---------------------------------------------------------------- BCNS
// Sections: 0 beacons, 1 strings.
struct BeaconRecord {
    StringRef id;
    StringRef uuid;
    StringRef mac;
    std::int32_t major;  // -1: not set
    std::int32_t minor;
    std::uint16_t floor;
    std::uint16_t reserved0;
    std::uint32_t reserved1;
    double x, y, z;
    double txPower;
    double exponent;
};
static_assert(sizeof(BeaconRecord) == 80);

// ---------------------------------------------------------------- PLCS
// Sections: 0 places, 1 outline points (PointRecord), 2 strings.
enum PlaceFlags : std::uint8_t {
    kPlaceWalkable = 1,
    kPlaceRestricted = 2,
};

struct PlaceRecord {
    StringRef id;
    StringRef name;
    StringRef category;
    std::uint16_t floor;
    std::uint8_t isRoom;  // 1 room, 0 point of interest
    std::uint8_t flags;   // PlaceFlags
    std::uint32_t firstPoint;
    std::uint32_t pointCount;
    std::uint32_t reserved;
    double x, y, z;
};
static_assert(sizeof(PlaceRecord) == 64);

}  // namespace libfloor::rt
