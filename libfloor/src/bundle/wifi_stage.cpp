// SPDX-License-Identifier: GPL-3.0-or-later
#include "wifi_stage.hpp"

#include <libfloor/io/number_format.hpp>
#include <libfloor/model/ids.hpp>
#include <libfloor/model/references.hpp>
#include <libfloor/wifi/fit_report.hpp>
#include <libfloor/wifi/observations.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace libfloor {

namespace {

bool hasEntryOf(const AccessPoint& ap, WifiModelKind kind) {
    for (const WifiModelParams& params : ap.models)
        if (params.model == toString(kind)) return true;
    return false;
}

bool hasParamsOf(const Building& building, WifiModelKind kind) {
    return std::any_of(building.accessPoints.begin(), building.accessPoints.end(),
                       [&](const AccessPoint& ap) { return hasEntryOf(ap, kind); });
}

// To 0.01, without trailing zeros ("-40", "2.25").
std::string decibels(double value) { return formatNumber(value, 2, TrailingZeros::Trim); }

// The empiric model of an access point: its own eld-empiric entries when it has them, else the
// thesis's values at its known position. nullopt without a position (nothing to predict from)
// or when its own entries are unusable (their errors are added to `diagnostics`).
std::optional<AccessPointModel> empiricModelOf(const WifiEnvironment& environment, const Building& building,
                                               std::size_t accessPointIndex, std::vector<Diagnostic>& diagnostics) {
    const AccessPoint& ap = building.accessPoints[accessPointIndex];
    if (hasEntryOf(ap, WifiModelKind::EmpiricLd))
        return compileAccessPointModel(environment, building, accessPointIndex, WifiModelKind::EmpiricLd, diagnostics);
    if (!ap.position || !isFinite(*ap.position)) return std::nullopt;
    const std::optional<std::size_t> floor = environment.floorIndex(ap.floor);
    if (!floor) return std::nullopt;
    AccessPointModel model;
    model.accessPointId = ap.id;
    model.kind = WifiModelKind::EmpiricLd;
    model.traits = traitsOf(WifiModelKind::EmpiricLd);
    model.perFloor.resize(environment.floorCount());
    model.everywhere = empiricParams(environment.toAbsolute(*floor, *ap.position));
    return model;
}

// Why the AP has no model of the requested kind, for the fallback's note.
std::string missingReason(const Building& building, const WifiStageOptions& options, bool fitted) {
    if (fitted) return "the references and walks hold too few readings of it to fit one";
    if (hasParamsOf(building, options.kind)) return "none given, and with other access points' parameters given nothing is fitted";
    if (!options.fitWhenMissing) return "none given, and fitting is off";
    return "none given, and the building has no references or walks to fit one";
}

Diagnostic fallbackNote(const Building& building, std::size_t apIndex, const AccessPointModel& model,
                        const WifiStageOptions& options, bool fitted) {
    const AccessPoint& ap = building.accessPoints[apIndex];
    // Regional eld-empiric entries have no building-wide set: name the first floor's.
    const PropagationParams* params = model.everywhere ? &*model.everywhere : nullptr;
    for (std::size_t f = 0; params == nullptr && f < model.perFloor.size(); ++f)
        if (model.perFloor[f]) params = &*model.perFloor[f];
    Diagnostic d;
    d.severity = Severity::Info;
    d.code = "wifi-model-empiric";
    d.elementId = ap.id;
    d.pointer = "/accessPoints/" + std::to_string(apIndex);  // not jsonPointerOf: that walks every element, per AP
    d.message = "access point '" + ap.id + "' has no '" + std::string(toString(options.kind)) + "' model (" +
                missingReason(building, options, fitted) + "); it is predicted with the empiric model '" +
                std::string(toString(WifiModelKind::EmpiricLd)) + "' (P0 " + decibels(params->txPower) + " dBm, exponent " +
                decibels(params->exponent) + (hasEntryOf(ap, WifiModelKind::EmpiricLd) ? ", its own parameters)" : ")");
    d.hint = "add references near it, or give its parameters, for a fitted model; mapcompiler build --no-empiric-fallback "
             "leaves it without predictions";
    return d;
}

rt::BundleAccessPoint tableEntry(const Building& building, const WifiEnvironment& environment, const AccessPoint& ap,
                                 const AccessPointModel* model) {
    rt::BundleAccessPoint entry;
    entry.id = ap.id;
    entry.bssids = ap.bssids;
    std::optional<std::size_t> floor = environment.floorIndex(ap.floor);
    const PropagationParams* params = nullptr;
    if (model != nullptr) {
        entry.model = std::string(toString(model->kind));
        params = floor ? model->paramsFor(*floor) : nullptr;
        if (params == nullptr && model->everywhere) params = &*model->everywhere;
        for (std::size_t f = 0; params == nullptr && f < model->perFloor.size(); ++f)
            if (model->perFloor[f]) params = &*model->perFloor[f];
    }
    if (params != nullptr) {
        entry.hasPosition = true;
        entry.x = params->position.x;
        entry.y = params->position.y;
        entry.z = params->position.z;
        // A position other than the access point's own known one came from a fit (now or
        // earlier): the walk simulator must not take it as the truth.
        const bool known = ap.position && isFinite(*ap.position) && floor;
        const Vec3 own = known ? environment.toAbsolute(*floor, *ap.position) : Vec3{};
        entry.positionEstimated = !known || std::abs(own.x - entry.x) + std::abs(own.y - entry.y) + std::abs(own.z - entry.z) > 1e-6;
        floor = storeyOf(environment, params->position.z);
        entry.txPower = params->txPower;
        entry.exponent = params->exponent;
        entry.floorAttenuation = params->slabAttenuation;
        for (std::size_t m = 0; m < kWallMaterialCount; ++m) entry.wallAttenuation[m] = static_cast<float>(params->wallAttenuation[m]);
        entry.doorAttenuation = static_cast<float>(params->wallAttenuation[kDoorObstacle]);
    } else if (ap.position && floor) {
        const Vec3 absolute = environment.toAbsolute(*floor, *ap.position);
        entry.hasPosition = true;
        entry.x = absolute.x;
        entry.y = absolute.y;
        entry.z = absolute.z;
    }
    // The environment's floors are the building's, in order.
    if (floor) {
        const std::string& floorId = environment.floorId(*floor);
        for (std::size_t i = 0; i < building.floors.size(); ++i)
            if (building.floors[i].id == floorId) entry.floor = static_cast<std::uint16_t>(i);
    }
    return entry;
}

}  // namespace

WifiModels prepareWifiModels(const Building& building, const WifiEnvironment& environment, const WifiStageOptions& options,
                             const WorkProgress& progress) {
    const WifiModelKind kind = options.kind;
    const bool fitWhenMissing = options.fitWhenMissing;
    WifiModels result;
    Building source = building;
    const bool hasReferences = !building.references.empty() || !building.walks.empty();
    const bool needsReferences = traitsOf(kind).fitted;
    const bool fits = fitWhenMissing && !building.accessPoints.empty() && !hasParamsOf(building, kind) && (hasReferences || !needsReferences);
    // Fitting takes nearly all of the time when it runs; compiling the models is quick.
    const double fitShare = fits ? 0.95 : 0.0;
    if (fits) {
        WifiFitRequest request;
        request.kinds = {kind};
        request.split = ReferenceSplitMode::None;
        request.writeBack = true;
        WifiFitReport report = fitWifiModels(source, request, progress.part(0.0, fitShare));
        result.diagnostics.insert(result.diagnostics.end(), report.diagnostics.begin(), report.diagnostics.end());
        result.fitted = true;
    }
    const WorkProgress compileProgress = progress.part(fitShare, 1.0);
    for (std::size_t i = 0; i < source.accessPoints.size(); ++i) {
        compileProgress.checkpoint(static_cast<double>(i) / static_cast<double>(source.accessPoints.size()));
        std::vector<Diagnostic> diagnostics;
        std::optional<AccessPointModel> model = compileAccessPointModel(environment, source, i, kind, diagnostics);
        // Entries of the kind that are unusable stay warnings: they are the operator's to fix, not to replace.
        if (!model && options.empiricFallback && !hasEntryOf(source.accessPoints[i], kind)) {
            model = empiricModelOf(environment, source, i, diagnostics);
            if (model) {
                diagnostics.clear();
                result.diagnostics.push_back(fallbackNote(source, i, *model, options, result.fitted));
                ++result.empiricFallbacks;
            }
        }
        // An access point without a model only lacks predictions: the rest of the bundle is fine.
        const bool positionWouldDo = options.empiricFallback && !hasEntryOf(source.accessPoints[i], kind);
        for (Diagnostic& d : diagnostics) {
            d.severity = Severity::Warning;
            d.hint = positionWouldDo ? "the access point gets no predictions; add references near it, give its parameters, "
                                       "or give it a known position (floor and x, y, z) for the empiric model"
                                     : "the access point gets no predictions; add references near it or give its parameters";
            result.diagnostics.push_back(std::move(d));
        }
        result.accessPoints.push_back(tableEntry(source, environment, source.accessPoints[i], model ? &*model : nullptr));
        if (model) {
            result.models.push_back(std::move(*model));
            result.accessPointOf.push_back(static_cast<std::uint16_t>(i));
        }
    }
    return result;
}

std::optional<SurveyCorrection> prepareSurveyCorrection(const Building& building, const WifiEnvironment& environment,
                                                        const WifiModels& models, std::vector<Diagnostic>& diagnostics,
                                                        const WorkProgress& progress,
                                                        std::vector<std::pair<std::size_t, Vec2>>* places) {
    auto note = [&](const std::string& code, const std::string& message) {
        Diagnostic d;
        d.severity = Severity::Info;
        d.code = code;
        d.elementId = building.id;
        d.message = message;
        diagnostics.push_back(std::move(d));
    };
    if (models.models.empty()) return std::nullopt;
    // Problems with the references were reported by the fit or the validation already.
    std::vector<Diagnostic> ignored;
    const ObservationSet observations = collectObservations(environment, building, collectReferenceSamples(building), ignored);
    std::vector<std::size_t> readingsOf(models.accessPointOf.begin(), models.accessPointOf.end());
    std::optional<SurveyCorrection> correction =
        fitSurveyCorrection(environment, models.models, readingsOf, observations, {}, progress);
    if (places != nullptr) {
        if (correction) {
            for (const FloorKriging& f : correction->kriging.floors)
                for (const Vec2& p : f.positions) places->push_back({f.floor, p});
        } else {
            for (const FloorSurveyResiduals& f : collectSurveyResiduals(environment, models.models, readingsOf, observations).floors)
                for (const Vec2& p : f.positions) places->push_back({f.floor, p});
        }
    }
    if (!correction) {
        note("wifi-survey-correction-skipped",
             "no survey correction: on every floor the survey places come from one reference or walk (or none reads a "
             "modelled access point), so nothing can be held out to choose its parameters; the models' predictions are "
             "stored as they are");
        return std::nullopt;
    }
    const KrigingHyperparameters& p = correction->kriging.parameters;
    note("wifi-survey-correction",
         "survey correction from " + std::to_string(correction->places) + " survey places (" +
             std::to_string(correction->detected) + " readings, " + std::to_string(correction->censored) +
             " non-detections above " + decibels(ResidualKrigingOptions{}.detectionLevel) + " dBm): length scale " +
             decibels(p.lengthScale) + " m, sigma " + decibels(std::sqrt(p.noiseVariance)) + " dB at a survey place, " +
             decibels(correction->kriging.priorSigma()) + " dB far from it; each reference or walk left out and predicted from " +
             "the others: " + decibels(correction->selection.crossValidatedRmse) + " dB RMS with the correction, " +
             decibels(correction->selection.uncorrectedRmse) + " dB with the model alone");
    return correction;
}

QuantizedPredictions predictAtVertices(const WifiEnvironment& environment, const WifiModels& models,
                                       const std::vector<PredictionPoint>& points, int threshold, const WorkProgress& progress,
                                       const ResidualKriging* correction, std::vector<double>* sigma) {
    constexpr std::size_t kBlock = 1 << 15;
    const std::size_t apCount = models.accessPoints.size();
    QuantizedPredictions result;
    result.threshold = static_cast<std::int8_t>(threshold);
    result.pointCount = points.size();
    result.modelCount = apCount;
    result.pointStart.push_back(0);
    for (std::size_t first = 0; first < points.size(); first += kBlock) {
        const std::size_t count = std::min(kBlock, points.size() - first);
        const std::vector<PredictionPoint> block(points.begin() + static_cast<std::ptrdiff_t>(first),
                                                 points.begin() + static_cast<std::ptrdiff_t>(first + count));
        std::vector<double> values =
            models.models.empty() ? std::vector<double>{} : predictAtPoints(environment, models.models, block, progress);
        if (correction != nullptr && !models.models.empty()) {
            const std::vector<double> blockSigma = applyResidualKriging(*correction, block, values, progress);
            if (sigma != nullptr) sigma->insert(sigma->end(), blockSigma.begin(), blockSigma.end());
        }
        const QuantizedPredictions q = quantizePredictions(values, models.models.empty() ? 0 : count, models.models.size(), threshold);
        const auto base = static_cast<std::uint32_t>(result.rssi.size());
        for (std::size_t p = 0; p < count; ++p) {
            if (!models.models.empty()) {
                for (std::uint32_t k = q.pointStart[p]; k < q.pointStart[p + 1]; ++k) {
                    result.model.push_back(models.accessPointOf[q.model[k]]);
                    result.rssi.push_back(q.rssi[k]);
                }
            }
            result.pointStart.push_back(models.models.empty() ? base : static_cast<std::uint32_t>(result.rssi.size()));
        }
        progress.checkpoint(static_cast<double>(first + count) / static_cast<double>(points.size()));
    }
    return result;
}

}  // namespace libfloor
