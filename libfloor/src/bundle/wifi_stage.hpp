// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The Wi-Fi stages of the build: the model parameters per access point (fitted to the
// references when the building has none of the chosen kind), the survey correction (kriging of
// the models' residuals at the survey places), then quantized predictions at the navigation
// model's vertices.

#include <libfloor/diagnostics.hpp>
#include <libfloor/model/building.hpp>
#include <libfloor/wifi/model_kind.hpp>
#include <libfloor/wifi/precomputed_predictions.hpp>
#include <libfloor/wifi/propagation_model.hpp>
#include <libfloor/wifi/residual_kriging.hpp>
#include <libfloor/wifi/wifi_environment.hpp>

#include <libfloor_rt/map_bundle.hpp>

#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

namespace libfloor {

struct WifiModels {
    std::vector<rt::BundleAccessPoint> accessPoints;  // every access point, building order
    std::vector<AccessPointModel> models;             // those with a usable model: the kind's, or the empiric fallback
    std::vector<std::uint16_t> accessPointOf;         // per model: its index in accessPoints
    std::size_t empiricFallbacks = 0;                 // of `models`, those predicted with the empiric fallback
    bool fitted = false;
    std::vector<Diagnostic> diagnostics;
};

struct WifiStageOptions {
    WifiModelKind kind = WifiModelKind::Ldcw;
    bool fitWhenMissing = true;
    bool empiricFallback = true;
};

// Fits on a copy of the building when `fitWhenMissing`, the building has references (or the
// kind needs none) and no access point has parameters of `kind`. An AP left without an entry of
// the kind but with a known position gets the empiric model (`empiricFallback`, an info naming
// it): its own eld-empiric parameters when it has them, else the thesis's P0 = -40 dBm, γ = 3.
// Every other AP left without a model is a warning: it gets no predictions, the build goes on.
// `progress` gets the fit's checkpoints (per access point, see fitWifiModel) and one per model compiled.
WifiModels prepareWifiModels(const Building& building, const WifiEnvironment& environment, const WifiStageOptions& options,
                             const WorkProgress& progress = {});

// The survey correction of `models` from the building's references and walks (all of them: the
// build has no held-out part). nullopt when there is nothing to learn from, with an info saying
// why; an info with the chosen hyperparameters and the cross-validated figures when it is made.
// `places` (when given) receives the survey places per environment floor, made or not.
std::optional<SurveyCorrection> prepareSurveyCorrection(const Building& building, const WifiEnvironment& environment,
                                                        const WifiModels& models, std::vector<Diagnostic>& diagnostics,
                                                        const WorkProgress& progress = {},
                                                        std::vector<std::pair<std::size_t, Vec2>>* places = nullptr);

// Predictions of every model at `points` (absolute positions), indexed by access point, with
// values below `threshold` left out; with `correction`, the survey correction is added before
// quantizing and `sigma` (when given) receives each point's σ in dB. Works in blocks of points
// to bound the memory used; `progress` gets a checkpoint per block, and a stop also ends the
// block's parallel workers.
QuantizedPredictions predictAtVertices(const WifiEnvironment& environment, const WifiModels& models,
                                       const std::vector<PredictionPoint>& points, int threshold,
                                       const WorkProgress& progress = {}, const ResidualKriging* correction = nullptr,
                                       std::vector<double>* sigma = nullptr);

}  // namespace libfloor
