// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The build pipeline: a building model in, one map bundle (docs/bundle-format.md) out.
//
//   validate → building geometry (the walls joined, once) and walkable surface → navigation mesh
//   → navigation grid → Wi-Fi (fit when there are references and no parameters; the empiric
//   model for APs at known positions left without one; the survey correction when there are
//   references or walks; predict at mesh and grid vertices; quantize) → 3D model (optional,
//   from the same building geometry) → chunks → container
//
// An error in any stage stops the build: `ok` is false, `bundle` is empty and the diagnostics
// name the element at fault. The bundle depends only on the building and the options (no time
// stamps, no thread-order effects); the timings beside it do not go into the file.

#include <libfloor/diagnostics.hpp>
#include <libfloor/model/building.hpp>
#include <libfloor/validate/input_limits.hpp>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <stop_token>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace libfloor {

struct MapBuildOptions {
    double clearance = 0.25;            // walkable-surface erosion radius, metres
    double maxEdgeLength = 2.0;         // navigation-mesh refinement bound, metres
    double gridSpacing = 0.25;          // gs, metres: a whole number of centimetres
    double gridVerticalSpacing = 0.05;  // gsz, metres
    // NGRD and WPGV chunks: off by default, the mesh (NMSH, WPMV) carries what the localizer's
    // default mesh filter needs; the grid is for TransitionModel::GridRandomWalk.
    bool includeGrid = false;
    std::string wifiModel = "ldcw";     // a model kind name (wifi/model_kind.hpp)
    bool fitWhenMissing = true;         // fit the model when references exist and no AP has its parameters
    bool empiricFallback = true;        // an AP left without the model but at a known position gets eld-empiric
    // Krig the models' residuals at the survey places into the predictions and store their σ
    // per point (WSMV/WSGV; libfloor/wifi/residual_kriging.hpp), when the building has
    // references or walks.
    bool surveyCorrection = true;
    int predictionThreshold = -100;     // dBm; weaker predictions are not stored
    // Bytes each prediction chunk (WPMV, WPGV) may take; when the values above the threshold
    // need more, every point keeps only its strongest K (libfloor/bundle/prediction_chunk.hpp).
    // 0 (the default): no budget, every value kept, since the cap costs the localizer accuracy
    // (docs/localizer.md "Real data"). 12 MiB keeps a bundle of ~45 000 mesh vertices within 16 MiB.
    std::size_t predictionBudgetBytes = 0;
    double predictionHeight = 1.2;      // metres above the walking surface (a phone in the hand)
    bool embedGlb = false;              // GLB3 chunk: the 3D building as binary glTF
    // What the build refuses up front ("floor-too-many-segments", ...; docs/limits.md). Not stored
    // in the bundle: the limits decide whether a bundle is made, never what is in it.
    InputLimits limits;
};

// What one stage took, for the summary; not part of the bundle.
struct MapBuildStageTime {
    std::string stage;  // "validate", "walkable-surface", "nav-mesh", "nav-grid", "wifi-fit", "survey-correction",
                        // "wifi-predict", "model-3d", "write"
    double seconds = 0.0;
};

struct MapBuildChunkSize {
    std::string id;  // "NMSH"
    std::size_t bytes = 0;
};

struct MapBuildCounts {
    std::size_t floors = 0;
    std::size_t meshVertices = 0;
    std::size_t meshTriangles = 0;
    std::size_t elevatorStops = 0;
    std::size_t gridVertices = 0;
    std::size_t gridEdges = 0;
    std::size_t accessPoints = 0;
    std::size_t modelledAccessPoints = 0;  // with a model (predictions stored): the chosen kind or the empiric fallback
    std::size_t empiricAccessPoints = 0;   // of those, predicted with the empiric fallback (eld-empiric)
    bool fitted = false;                   // the parameters were fitted during this build
    bool surveyCorrected = false;          // the survey correction is in the predictions (and WSMV/WSGV written)
    std::size_t surveyPlaces = 0;          // survey places the correction learnt from
    std::size_t meshPredictions = 0;       // stored values (above the threshold, within the budget)
    std::size_t gridPredictions = 0;
    std::size_t meshPredictionsAboveThreshold = 0;  // before the budget's cap
    std::size_t gridPredictionsAboveThreshold = 0;
    std::size_t meshMaxPerPoint = 0;       // the budget's cap K per mesh vertex; 0: none was needed
    std::size_t gridMaxPerPoint = 0;
    std::size_t beacons = 0;
    std::size_t places = 0;
    std::size_t walls = 0;
};

// The survey the build saw, for planning the next one (`mapcompiler plan --survey-svg`,
// libfloor/plan/survey_plan.hpp); informative, not part of the bundle.
struct MapBuildSurvey {
    struct Place {
        std::uint16_t floor = 0;  // building floor index
        double x = 0.0, y = 0.0;
    };
    // The survey places: static references (one per reference) and walk scans at their
    // interpolated positions, per floor. Empty when the building has neither, no access point
    // has a model, or the survey correction is turned off.
    std::vector<Place> places;
    // The survey correction's kriging hyperparameters when it was made (residual_kriging.hpp).
    bool corrected = false;
    double lengthScale = 0.0;     // ℓ, metres
    double signalVariance = 0.0;  // σ_f², dB²
    double noiseVariance = 0.0;   // σ_n², dB²
};

struct MapBuildResult {
    std::vector<std::byte> bundle;  // the complete file; empty when !ok
    std::vector<MapBuildStageTime> timings;
    std::vector<MapBuildChunkSize> chunks;  // in file order
    MapBuildCounts counts;
    std::vector<std::pair<std::string, std::string>> parameters;  // as stored in META, sorted by key
    std::vector<Diagnostic> diagnostics;
    MapBuildSurvey survey;
    bool ok = false;
    bool cancelled = false;  // stopped on request: no bundle, no error diagnostics
};

// Reported at the start (done == false) and the end (done == true) of every stage, and while a
// stage runs (intermediate == true) at its natural steps: per floor, wall, access point, block
// of points or chunk. Intermediate reports of the Wi-Fi fit come from its worker threads, one at
// a time; all others from the thread that called buildMapBundle.
struct MapBuildProgress {
    std::string_view stage;
    int index = 0;  // 0-based
    int count = 0;  // stages in this build
    bool done = false;
    bool intermediate = false;
    double fraction = 0.0;  // of this stage done: 0 at its start, 1 at its end
    double seconds = 0.0;   // when done
};
using MapBuildProgressCallback = std::function<void(const MapBuildProgress&)>;

// Never throws for bad input or options: they give error diagnostics ("build-option-invalid",
// the validation codes, the input limits' codes, the navigation and Wi-Fi stages' codes).
// `stop` is checked before every stage, after its start is reported, so a progress callback may
// request the stop and the stage it announced does not run; and at every intermediate report,
// after it is made, so a stop ends a running stage at its next step (result.cancelled).
MapBuildResult buildMapBundle(const Building& building, const MapBuildOptions& options = {},
                              const MapBuildProgressCallback& progress = {}, std::stop_token stop = {});

// The producer field the bundles carry ("libfloor 0.1.0").
std::string_view bundleProducer();

}  // namespace libfloor
