// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The expected-accuracy map: per navigation-mesh triangle of a compiled bundle, a Cramér–Rao-type
// bound on the horizontal position error the localizer can reach there (docs/planning.md).
//
//   radio     For every transmitter heard at the triangle (the stored prediction at all three
//             vertices at least the detection level), the Fisher information of one reading
//             g gᵀ / σ², where g is the gradient of its radio map (dB/m) and
//             σ² = scan noise² + the map's own variance (the bundle's kriging σ at the vertices
//             when it has one, else a model σ). Access points: the gradient of the stored
//             predictions, least squares over each vertex's ring of neighbours (which smooths the
//             1 dB quantization), averaged over the triangle's vertices. Beacons: the bundle's
//             log-distance model, analytically.
//   motion    The filter carries what earlier scans said along the path walked since: the radio
//             information is averaged over the triangles reachable within `walkRadiusM` through
//             the mesh (so along a corridor, not through its walls) and counted `scansCombined`
//             times.
//   geometry  The walkable surface confines the position: along each of 8 directions the
//             walkable chord L through the triangle's centroid (to the mesh boundary, at most
//             `maxChordM`) gives the information 12 / L² of a uniform position on it (variance
//             L²/12); the 8 directions are averaged so that a disc of diameter L gets 12/L² in
//             every direction. In a corridor this is large across and small along.
//
//   ambiguity The three terms above are local: they miss a place whose readings look like those
//             of a place far away (two mirrored wings, a long corridor heard from one end).
//             On samples of each floor (one triangle per square cell of `ambiguityCellM`), the
//             readings' distance D²(s, u) = Σ over transmitters of (level_s − level_u)² / σ̄²
//             (levels clamped at the detection level, so not hearing is evidence too; σ̄² the
//             mean of the two variances) gives a posterior over the floor's samples after
//             `scansCombined` noise-free scans at s, weight area_u · exp(−scansCombined · D²/2);
//             its RMS distance from s is the ambiguity A_s, given to every triangle of s's cell.
//
//   J = geometry + scansCombined · mean over the reach of radio;
//   bound = max(sqrt(trace J⁻¹), A)
//
// The bound is an RMS horizontal error in metres for the right floor. Floor figures are
// area-weighted over the floor's triangles (stairs count with the floor they start on).
// Deterministic: the same bundle and options give the same numbers.

#include <libfloor/model/vec.hpp>

#include <libfloor_rt/map_bundle.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <stop_token>
#include <string>
#include <vector>

namespace libfloor {

struct AccuracyMapOptions {
    double detectionDbm = -90.0;     // Wi-Fi readings weaker than this are not reported (phones, the simulator)
    double bleDetectionDbm = -100.0; // beacons
    double scanSigmaDb = 4.0;        // a reading around the true mean: fast fading and shadowing the map misses
    double modelSigmaDb = 4.0;       // the map's error where the bundle stores no σ (no survey correction)
    double walkRadiusM = 4.0;        // the reach of the motion model, metres along the mesh
    double scansCombined = 3.0;      // scans the filter combines within that reach
    double maxChordM = 60.0;         // longest walkable chord the geometry term looks along
    double ambiguityCellM = 2.0;     // sample spacing of the ambiguity term; grown on a floor so that it
    std::size_t maxSamplesPerFloor = 1500;  // keeps at most this many samples
    double targetM = 3.0;            // for the share of area under the target
};

// Empty when usable, else which option is wrong and why.
std::string checkAccuracyMapOptions(const AccuracyMapOptions& options);

// Symmetric 2×2 Fisher information: xx, xy, yy (1/m²).
using Information2 = std::array<double, 3>;

// A transmitter's mean RSSI (dBm) and its σ² (dB², scan noise included) at every mesh vertex,
// NaN where it is not predicted.
struct TransmitterField {
    std::string id;
    std::vector<double> rssi;
    std::vector<double> variance;
    double detectionDbm = -90.0;
};

// What the bound is made of, per triangle of the bundle's navigation mesh.
struct AccuracyModel {
    std::vector<Vec2> vertex;             // mesh vertices, x/y
    std::vector<double> vertexZ;          // absolute z of the walking surface
    double phoneHeight = 1.2;             // above it, where the bundle predicted
    std::vector<double> floorElevation;   // per floor
    std::vector<std::array<std::uint32_t, 3>> corners;  // per triangle
    std::vector<std::uint32_t> ringStart; // each vertex's neighbours: ring[ringStart[v] .. ringStart[v+1])
    std::vector<std::uint32_t> ring;
    std::vector<Vec2> centroid;
    std::vector<std::uint16_t> floor;
    std::vector<double> area;             // m², of the 2D triangle
    std::vector<Information2> geometry;   // the walkable-extent term
    std::vector<Information2> radio;      // one scan of every transmitter in the bundle, before the reach average
    std::vector<std::uint32_t> reachStart;  // triangles within walkRadiusM: reach[reachStart[t] .. reachStart[t+1])
    std::vector<std::uint32_t> reach;
    // The ambiguity term's samples: a triangle each, per floor; every triangle's sample.
    std::vector<std::uint32_t> sampleTriangle;
    std::vector<double> sampleArea;          // of the triangles the sample stands for
    std::vector<std::uint32_t> floorSampleStart;  // per floor: samples floorSampleStart[f] .. [f+1]
    std::vector<std::uint32_t> sampleOf;     // per triangle
    // Per floor, D² between its samples (row-major, that floor's count squared), summed over
    // every transmitter of the bundle.
    std::vector<std::vector<float>> distance2;
    std::vector<std::string> floorIds;
    std::size_t accessPointsHeard = 0;    // transmitters heard at some triangle
    std::size_t beaconsHeard = 0;
    AccuracyMapOptions options;
};

struct FloorAccuracy {
    std::string floorId;
    double areaM2 = 0.0;
    double medianM = 0.0;              // area-weighted quantiles of the bound
    double p90M = 0.0;
    double shareUnderTarget = 0.0;     // of the area, bound ≤ targetM
};

struct AccuracyMap {
    std::vector<double> boundM;        // per mesh triangle
    std::vector<double> localM;        // of which the local part sqrt(trace J⁻¹)
    std::vector<double> ambiguityM;    // and the ambiguity A
    std::vector<FloorAccuracy> floors; // the bundle's floor order
    double targetM = 3.0;
};

// The mesh, the bundle's access-point predictions (with σ) and beacons of `bundle`.
// `options` must pass checkAccuracyMapOptions.
// `stop` is checked between stages and transmitters: once a stop is requested the function
// returns at once with a model that is not complete, for the caller (who asked) to throw away.
AccuracyModel prepareAccuracyModel(const rt::MapBundle& bundle, const AccuracyMapOptions& options,
                                   std::stop_token stop = {});

// What one transmitter adds: its Fisher information per triangle (one reading) and its level
// and variance at the ambiguity samples.
struct TransmitterContribution {
    std::vector<Information2> information;
    std::vector<double> sampleLevel;     // dBm, clamped at the detection level
    std::vector<double> sampleVariance;  // dB²
    bool heard() const;                  // at some triangle
};

// A beacon's field as the bundle models it (log-distance from `txPower` at 1 m, no walls or
// slabs: heard on its own storey only), variance scan² + model².
TransmitterField beaconField(const AccuracyModel& model, std::uint16_t floor, Vec3 absolutePosition, double txPower,
                             double exponent);

// From the transmitter's field at the model's vertices (sizes must match: std::invalid_argument
// otherwise).
TransmitterContribution transmitterContribution(const AccuracyModel& model, const TransmitterField& field);

// The bound per triangle and the floor figures, with `extra` transmitters (e.g. proposed
// devices) added to the bundle's. `stop` as for prepareAccuracyModel, checked per floor.
AccuracyMap evaluateAccuracy(const AccuracyModel& model, const std::vector<TransmitterContribution>& extra = {},
                             std::stop_token stop = {});

// The same for one floor only (the others' figures are left at zero and their bounds NaN): what
// the placement search scores candidates with.
AccuracyMap evaluateFloorAccuracy(const AccuracyModel& model, std::uint16_t floor,
                                  const std::vector<TransmitterContribution>& extra = {});

// Area-weighted quantile q ∈ [0, 1] of per-triangle values over the triangles of `floor`.
double areaQuantile(const AccuracyModel& model, const std::vector<double>& values, std::uint16_t floor, double q);

}  // namespace libfloor
