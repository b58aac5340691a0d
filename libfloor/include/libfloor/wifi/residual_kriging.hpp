// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The survey correction: Gaussian-process regression (kriging) of each access point's residuals
// r = measured − model at the survey places, with the fitted propagation model as the prior
// mean. Near the survey the corrected map follows the measurements, far from it the correction
// falls back to 0 (the model alone) and its uncertainty to the prior's.
//
// - Places are the survey places (static references, walk scans at their interpolated
//   positions) of one floor; floors are independent (no correlation across floors). Every
//   modelled access point has a residual at every place of the floor:
//     detected      r = mean reading − prediction;
//     censored      not heard, predicted above the detection level L: r = ρ·(L − prediction)
//                   (< 0): L is the strongest value the phone could have missed, so the map is
//                   pulled down towards the level but not below it. ρ = 1, or with
//                   `weighNonDetections` chosen in [0, 1] by the cross-validation below (phones
//                   also miss access points they could hear, so a non-detection may be weaker
//                   evidence than a reading);
//     below level   not heard, predicted at most L: r = 0 (both agree: nothing to hear).
//   So all access points share the places and the kernel matrix of a floor: one Cholesky
//   factorisation per floor serves them all (α = K⁻¹ r per access point).
// - Kernel: Matérn 3/2 in the plane, k(d) = σ_f² (1 + √3 d/ℓ) exp(−√3 d/ℓ), plus noise σ_n² on
//   the diagonal.
// - Hyperparameters ℓ, σ_f², σ_n² (shared by all access points and floors) come from the
//   training places only: leave-one-source-out cross-validation (a walk or a static reference
//   held out at a time) over a log-spaced grid of ℓ and of the noise ratio σ_n²/σ_f² within the
//   options' bounds, scored by the squared error of the held-out detected readings; then σ_f²
//   is set so that those held-out errors, divided by their predicted standard deviations, have
//   unit mean square. Holding out whole walks keeps a walk's own offset and its along-track
//   correlation from passing for spatial signal. The held-out errors are linear in ρ, so each
//   candidate gets its best ρ in closed form.
// - Prediction at a point: the correction k*ᵀ α per access point, and the predictive standard
//   deviation σ = sqrt(σ_n² + σ_f² − k*ᵀ K⁻¹ k*), shared by all access points: small near the
//   survey, sqrt(σ_n² + σ_f²) far from it and on floors without survey places. k* is truncated
//   beyond `kernelCutoff` length scales (k < 0.2 % of σ_f² at 5 ℓ), found with a uniform grid
//   of the places, so a point costs only the places around it.

#include <libfloor/model/vec.hpp>
#include <libfloor/wifi/model_fitting.hpp>
#include <libfloor/wifi/observations.hpp>
#include <libfloor/wifi/precomputed_predictions.hpp>
#include <libfloor/wifi/propagation_model.hpp>
#include <libfloor/wifi/wifi_environment.hpp>
#include <libfloor/work_progress.hpp>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace libfloor {

struct ResidualKrigingOptions {
    // dBm. Phones report down to about −93 dBm (ILC site 1: no reading below); −95 dBm is the
    // level the localizer's scan quality and the synthetic survey treat as not heard.
    double detectionLevel = -95.0;
    bool censoredNonDetections = true;  // false: non-detections are left out (residual 0)
    // Weigh the censored residuals by ρ ∈ [0, 1] chosen by the cross-validation (else ρ = 1).
    // Off: the cross-validation scores detected readings only, which non-detections cannot
    // help to predict, so it favours ρ near 0 even where they are true (0.01 on the synthetic
    // shadow of test_residual_kriging, 0.22 on ILC site 1; docs/wifi-models.md).
    bool weighNonDetections = false;
    // Search bounds, log-spaced grids (then one refinement by half a step around the best).
    double minLengthScale = 1.0;  // metres
    double maxLengthScale = 32.0;
    int lengthScaleSteps = 11;
    double minNoiseRatio = 1.0 / 16.0;  // σ_n² / σ_f²
    double maxNoiseRatio = 16.0;
    int noiseRatioSteps = 9;
    double kernelCutoff = 5.0;  // length scales beyond which k* is taken as 0
    // The search costs a factorisation of every floor's n × n kernel per candidate: above this
    // many places a floor is scored on every k-th place (in survey order, so each source keeps
    // its run), and the chosen kernel then fitted to all of them.
    std::size_t maxCrossValidationPlaces = 800;
};

enum class SurveyResidualKind : std::uint8_t { Detected, Censored, BelowLevel };

// One floor's places and every modelled access point's residual there. The places are grouped
// by source: the cross-validation holds out each run of consecutive places of one source.
struct FloorSurveyResiduals {
    std::size_t floor = 0;               // environment floor index
    std::vector<Vec2> positions;         // per place, absolute x/y
    std::vector<std::uint32_t> source;   // per place: index into SurveyResiduals::sources
    std::vector<std::uint32_t> models;   // the columns: models with a non-zero residual on this floor, ascending
    std::vector<double> residual;        // column-major: residual[c * places + j], dB
    std::vector<SurveyResidualKind> kind;  // the same layout
    std::size_t placeCount() const { return positions.size(); }
};

struct SurveyResiduals {
    std::size_t modelCount = 0;
    double detectionLevel = -95.0;
    std::vector<std::string> sources;          // reference/walk ids, sorted
    std::vector<FloorSurveyResiduals> floors;  // floors with places, ascending floor index
    int detected = 0;  // entries of each kind over all floors and columns
    int censored = 0;
};

// `models` are the access points' compiled models; `readingsOf[m]` is model m's index in
// `observations.readings` (its building access point). Places where a model has no parameter
// set (a regional model without the floor) give that model no column on the floor.
// Static references scanned several times give one place with the mean reading.
SurveyResiduals collectSurveyResiduals(const WifiEnvironment& environment, const std::vector<AccessPointModel>& models,
                                       const std::vector<std::size_t>& readingsOf, const ObservationSet& observations,
                                       const ResidualKrigingOptions& options = {}, const WorkProgress& progress = {});

struct KrigingHyperparameters {
    double lengthScale = 0.0;     // ℓ, metres
    double signalVariance = 0.0;  // σ_f², dB²
    double noiseVariance = 0.0;   // σ_n², dB²
    double nonDetectionWeight = 1.0;  // ρ: censored residuals enter as ρ·(L − prediction)
};

struct KrigingSelection {
    KrigingHyperparameters parameters;
    double crossValidatedRmse = 0.0;  // held-out detected readings, model + correction, dB
    double uncorrectedRmse = 0.0;     // the same readings, model alone
    int scoredReadings = 0;
    int candidates = 0;               // hyperparameter sets evaluated
};

// nullopt when there is nothing to learn from: no detected reading, or no source that leaves
// others on its floor to predict it from.
std::optional<KrigingSelection> selectKrigingHyperparameters(const SurveyResiduals& residuals,
                                                             const ResidualKrigingOptions& options = {},
                                                             const WorkProgress& progress = {});

// One floor's fitted correction.
struct FloorKriging {
    std::size_t floor = 0;
    std::vector<Vec2> positions;        // places, in cell order
    std::vector<std::uint32_t> models;  // columns
    std::vector<double> weights;        // α, place-major: weights[j * models.size() + c]
    std::vector<double> inverse;        // (K + σ_n² I)⁻¹ · σ_f², places × places, symmetric
    // Uniform grid of the places: cell (i, k) holds places cellStart[k * columns + i] ..
    // cellStart[k * columns + i + 1].
    Vec2 origin;
    double cellSize = 1.0;
    std::size_t columns = 0;
    std::size_t rows = 0;
    std::vector<std::uint32_t> cellStart;
};

struct ResidualKriging {
    KrigingHyperparameters parameters;
    double cutoffDistance = 0.0;  // metres
    std::size_t modelCount = 0;
    std::vector<FloorKriging> floors;  // ascending floor index
    // σ far from the survey: sqrt(σ_n² + σ_f²).
    double priorSigma() const;
};

ResidualKriging fitResidualKriging(const SurveyResiduals& residuals, const KrigingHyperparameters& parameters,
                                   const ResidualKrigingOptions& options = {});

// Adds the correction to `predictions` (row-major points × modelCount, dBm; NaN entries, where
// a model has no parameter set, stay NaN) and returns each point's σ in dB. Parallel over
// points; every value depends only on its point. Throws std::invalid_argument when the sizes do
// not match.
std::vector<double> applyResidualKriging(const ResidualKriging& kriging, const std::vector<PredictionPoint>& points,
                                         std::vector<double>& predictions, const WorkProgress& progress = {});

// Collect, select and fit in one: what the map build and fit-wifi run. nullopt when there is
// nothing to learn from (see selectKrigingHyperparameters).
struct SurveyCorrection {
    KrigingSelection selection;
    ResidualKriging kriging;
    int places = 0;    // survey places used
    int detected = 0;  // residual entries by kind
    int censored = 0;
};
std::optional<SurveyCorrection> fitSurveyCorrection(const WifiEnvironment& environment,
                                                    const std::vector<AccessPointModel>& models,
                                                    const std::vector<std::size_t>& readingsOf,
                                                    const ObservationSet& observations,
                                                    const ResidualKrigingOptions& options = {},
                                                    const WorkProgress& progress = {});

// Scores models (optionally corrected) on held-out observations: `detected` over every reading
// of a modelled access point where its model predicts (as evaluateAccessPointModel does);
// `withNonDetections` adds every place where a modelled access point was not heard, with the
// error max(0, prediction − detectionLevel) (so the same entries count with and without the
// correction).
struct CorrectedScore {
    ResidualStats detected;
    ResidualStats withNonDetections;
};
CorrectedScore scorePredictions(const WifiEnvironment& environment, const std::vector<AccessPointModel>& models,
                                const std::vector<std::size_t>& readingsOf, const ObservationSet& observations,
                                const ResidualKriging* correction, double detectionLevel);

}  // namespace libfloor
