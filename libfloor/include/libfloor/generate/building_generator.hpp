// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Synthetic buildings and synthetic surveys, for benchmarks, tests and the samples.

#include <libfloor/model/building.hpp>

#include <cstdint>

namespace libfloor {

struct GeneratorOptions {
    int floors = 5;
    double width = 100.0;   // x extent, metres
    double depth = 100.0;   // y extent, metres
    int accessPoints = 50;
    std::uint64_t seed = 1;
    bool knownApPositions = true;
};

// An office-like building: per floor a ring of corridors around a core with stairs and an
// elevator, rooms with doors and windows on both sides; deterministic for a given seed.
Building generateBuilding(const GeneratorOptions& options);

// The documented model used to synthesize reference measurements (samples/README.md):
// log-distance with a per-floor attenuation and Gaussian shadowing noise.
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
// polygons and non-walkable rooms), with readings of every access point that has a known
// position. Ids are "ref-<n>", unique in the building.
void synthesizeReferences(Building& building, const SurveyOptions& options);

}  // namespace libfloor
