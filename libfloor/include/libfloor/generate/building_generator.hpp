// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Synthetic buildings and synthetic surveys, for benchmarks, tests and the samples.

#include <libfloor/model/building.hpp>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace libfloor {

struct GeneratorOptions {
    int floors = 5;
    double width = 100.0;   // x extent, metres
    double depth = 100.0;   // y extent, metres
    int accessPoints = 50;
    std::uint64_t seed = 1;
    bool knownApPositions = true;
    double floorHeight = 3.5;  // floor to floor, metres
};

// An office-like building: per floor an outline with concrete outer walls and windows, corridors
// along x joined by a hall along y at the middle of the building, rows of rooms with doors on both
// sides of every corridor, and a core beside the hall with a stairwell (a straight stair of three
// quads with a landing between each pair of floors, cut out of the upper floor) and an elevator
// serving every floor. Ids read "F<floor>-wall-<n>", "F<floor>-room-<n>", "ap-<n>", ...
// Deterministic for a given seed. Throws std::invalid_argument for options it cannot build
// (fewer than 1 floor, a width under 24 m, a depth under 12 m, negative AP counts, ...).
Building generateBuilding(const GeneratorOptions& options);

// The fewest doors generateBuilding(options) puts on any floor, from the layout alone (nothing is
// generated): every room of a row has a door to its corridor and no room is wider than 7.7 m, so
// each half row of length L holds at least ceil(L / 7.7) of them. Lets a caller refuse options
// beyond InputLimits::maxDoorsPerFloor before generating (mapcompiler generate); the exact counts
// are only known once generated. Options checkOptions refuses give 0.
std::size_t leastDoorsPerFloor(const GeneratorOptions& options);

// The documented model used to synthesize reference measurements (samples/README.md):
// log-distance with a per-floor attenuation and Gaussian shadowing noise. For a transmitter at
// building-frame height z_ap = elevation(AP floor) + AP z and a phone at z_rx likewise,
//
//   d    = max(1 m, |(x_ap, y_ap, z_ap) - (x_rx, y_rx, z_rx)|)
//   n    = number of floors whose elevation e satisfies min(z_ap, z_rx) < e <= max(z_ap, z_rx)
//   P    = txPower - 10 * exponent * log10(d / 1 m) - floorAttenuation * n
//   RSSI = round(P + sigma * g),  g ~ N(0, 1) drawn by Box-Muller from mt19937_64(seed)
//
// rounded to whole dBm as phones report it; a reading with RSSI < sensitivity is not reported.
struct SurveyModel {
    double txPower = -40.0;         // RSSI at 1 m, dBm
    double exponent = 2.5;
    double floorAttenuation = 15.0; // dB per floor between AP and receiver
    double noiseSigma = 3.0;        // dB
    double sensitivity = -95.0;     // weaker readings are not reported
};

struct SurveyOptions {
    int count = 40;                 // reference measurements to add, spread over all floors
    int scansPerReference = 3;
    double phoneHeight = 1.2;
    std::uint64_t seed = 1;
    SurveyModel model;
};

// Adds `count` reference measurements at walkable places (inside add polygons, outside remove
// polygons, elevator shafts and non-walkable rooms, at least 0.3 m from every wall's centre line),
// sampled uniformly over the walkable area of all floors together, with readings of every access
// point that has a known position (others are skipped). Reference n added is stamped
// timeMs = 60000 * n and carries `scansPerReference` scans 2000 ms apart, starting at its timeMs.
// Readings list the access points in building order and their BSSIDs in order; BSSID k of access
// point i is reported on 2.4 GHz channel {1, 6, 11}[i mod 3] when k is even and on 5 GHz channel
// {36, 40, 44, 48}[i mod 4] when k is odd. Ids are "ref-<n>", unique in the building.
// Deterministic for a given building and options. Throws std::invalid_argument for a negative
// count, fewer than one scan per reference or a negative noise, and std::runtime_error when the
// building has no walkable area to place references in.
void synthesizeReferences(Building& building, const SurveyOptions& options);

struct WalkSurveyOptions {
    std::int64_t scanIntervalMs = 2000;  // one scan every interval from the first waypoint's time
    std::uint64_t seed = 1;
    SurveyModel model;
};

// Replaces the scans of `walk` by synthetic ones: one scan every scanIntervalMs from the first to
// the last waypoint, made at the walk's interpolated position and phoneHeight with the model
// above. The readings come from `transmitters`, access points with positions that may differ
// from what the building records (to survey a building whose AP positions are hidden); their
// BSSIDs and order give the readings' order and frequencies as for synthesizeReferences.
// Throws std::invalid_argument when the walk's floor is unknown or the interval is not positive.
void synthesizeWalkScans(const Building& building, ReferenceWalk& walk,
                         const std::vector<AccessPoint>& transmitters, const WalkSurveyOptions& options);

// The model's noiseless prediction P (dBm) from a transmitter to a receiver (both z floor-local).
// Throws std::invalid_argument when either floor id is unknown.
double predictSurveyRssi(const Building& building, const SurveyModel& model,
                         const std::string& transmitterFloor, Vec3 transmitter,
                         const std::string& receiverFloor, Vec3 receiver);

// Whether a survey may stand at `position` on `floor` (the walkable test of synthesizeReferences).
bool isSurveyWalkable(const Building& building, const Floor& floor, Vec2 position);

// Frequency in MHz that the synthetic survey reports for BSSID `bssidIndex` of access point
// `accessPointIndex` (see synthesizeReferences).
int surveyFrequency(std::size_t accessPointIndex, std::size_t bssidIndex);

}  // namespace libfloor
