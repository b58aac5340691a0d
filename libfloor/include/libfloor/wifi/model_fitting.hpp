// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Fitting the models to reference readings (thesis 2.7.6): per access point, minimise the sum
// of squared RSSI errors (2.112) over its parameters.
//
// - P0, γ and the attenuations enter linearly: for a given transmitter position they are the
//   exact solution of a box-constrained linear least-squares problem (P0 ∈ [−90, −10] dBm,
//   γ ∈ [1, 6], attenuations ∈ [−30, 0] dB, plus a tiny ridge towards the empiric values so that
//   a material never crossed keeps its empiric attenuation).
// - A known position (AccessPoint::position, when useKnownPositions) is kept.
// - An unknown position is searched in two stages, because the error jumps at every wall and
//   slab: a global stage evaluates a grid of candidate positions over the building's bounding
//   box on every floor (solving the linear part exactly at each), then Nelder–Mead refines the
//   best few well-separated candidates. For the wall model the global stage scores candidates
//   with slabs only (wallsInGlobalStage = false) to keep it affordable; the refinement uses walls.
//   Positions are held within the bounding box plus a margin by a penalty growing linearly with
//   the distance outside; the "inside" kinds use the distance outside the building instead
//   (thesis L4414–4421: linear, so the target stays continuous).
// - Regional kinds fit one set per floor from that floor's readings, plus a building-wide set
//   from all readings, used on floors with too few readings.
// - An access point with fewer than minObservations readings, or with all readings from one
//   place, is not fitted and is reported.
// Access points are fitted in parallel; each result depends only on its own data.

#include <libfloor/model/building.hpp>
#include <libfloor/wifi/model_kind.hpp>
#include <libfloor/wifi/observations.hpp>
#include <libfloor/wifi/propagation_model.hpp>
#include <libfloor/wifi/wifi_environment.hpp>
#include <libfloor/work_progress.hpp>

#include <string>
#include <string_view>
#include <vector>

namespace libfloor {

struct WifiFitOptions {
    int minObservations = 8;
    bool useKnownPositions = true;
    int candidatesPerFloor = 400;     // global stage grid size per floor (spacing at least 1 m)
    int refinedStarts = 4;            // candidates refined by Nelder–Mead
    int maxEvaluations = 300;         // per refinement
    bool wallsInGlobalStage = false;
    double candidateHeight = 2.5;     // floor-local z of the candidates (capped below the ceiling)
    double outsideMargin = 10.0;      // metres around the bounding box allowed for non-inside kinds
    double outsidePenalty = 100.0;    // dB² per reading and metre outside the allowed region
    double ridge = 1e-6;              // dB²: keeps degenerate problems well posed
};

enum class ApFitStatus {
    Fitted,
    Given,               // eld-empiric: parameters given, only scored
    TooFewObservations,  // fewer than minObservations readings
    SinglePlace,         // all readings from one place
    NoPosition,          // eld-empiric needs a known position
};

std::string_view toString(ApFitStatus status);

struct AccessPointFit {
    std::string accessPointId;
    ApFitStatus status = ApFitStatus::TooFewObservations;
    int observations = 0;   // training readings
    int places = 0;         // distinct places among them
    double rmse = 0.0;      // on the training readings (Fitted/Given only)
    AccessPointModel model; // valid for Fitted/Given
    bool hasModel() const { return status == ApFitStatus::Fitted || status == ApFitStatus::Given; }
};

struct WifiModelFit {
    WifiModelKind kind = WifiModelKind::Ld;
    std::vector<AccessPointFit> accessPoints;  // building.accessPoints order
};

// Fits the access points in parallel. `progress` gets a checkpoint per access point fitted, from
// the worker thread that fitted it, one at a time; a stop requested ends every worker before its
// next access point and throws WorkCancelled here.
WifiModelFit fitWifiModel(const WifiEnvironment& environment, const Building& building,
                          const ObservationSet& training, WifiModelKind kind, const WifiFitOptions& options = {},
                          const WorkProgress& progress = {});

// Squared-error sums of a model on readings.
struct ResidualStats {
    double sumSquared = 0.0;
    int count = 0;
    double rmse() const;
};

ResidualStats evaluateAccessPointModel(const WifiEnvironment& environment, const AccessPointModel& model,
                                       const ObservationSet& observations, std::size_t accessPointIndex);

// Replaces each fitted access point's entries of the fit's kind in AccessPoint::models by the
// fitted ones (regional kinds: one entry per fitted floor with `region` set, and the
// building-wide one with an empty region). Access points that were not fitted keep theirs.
void applyWifiModelFit(Building& building, const WifiEnvironment& environment, const WifiModelFit& fit,
                       const ObservationSet& training);

}  // namespace libfloor
