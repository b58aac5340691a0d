// SPDX-License-Identifier: GPL-3.0-or-later
#include <libfloor/bundle/map_build.hpp>

#include "bundle_chunks.hpp"
#include "model_3d_chunk.hpp"
#include "wifi_stage.hpp"

#include <libfloor/bundle/bundle_writer.hpp>
#include <libfloor/bundle/prediction_chunk.hpp>
#include <libfloor/nav/nav_grid.hpp>
#include <libfloor/nav/nav_grid_payload.hpp>
#include <libfloor/nav/nav_mesh.hpp>
#include <libfloor/nav/walkable_surface.hpp>
#include <libfloor/validate/validate.hpp>
#include <libfloor/wifi/model_kind.hpp>
#include <libfloor/wifi/wifi_environment.hpp>
#include <libfloor/work_progress.hpp>

#include <libfloor_rt/bundle_records.hpp>
#include <libfloor_rt/map_bundle.hpp>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <exception>
#include <optional>

#ifndef FLOOR_VERSION
#define FLOOR_VERSION "0.0.0"
#endif

namespace libfloor {

namespace {

std::string number(double value) {
    if (value == 0.0) return "0";
    char buffer[64];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    return std::string(buffer, result.ptr);
}

Diagnostic optionError(const std::string& option, const std::string& message) {
    Diagnostic d;
    d.code = "build-option-invalid";
    d.message = "option " + option + ": " + message;
    return d;
}

std::vector<Diagnostic> checkOptions(const MapBuildOptions& o) {
    std::vector<Diagnostic> errors;
    if (!(o.clearance >= 0.0 && o.clearance <= 2.0)) errors.push_back(optionError("clearance", "must be 0 to 2 metres, not " + number(o.clearance)));
    if (!(o.maxEdgeLength >= 0.1 && o.maxEdgeLength <= 100.0))
        errors.push_back(optionError("max-edge", "must be 0.1 to 100 metres, not " + number(o.maxEdgeLength)));
    const double cm = o.gridSpacing * 100.0;
    if (!(cm >= 1.0 && cm <= 500.0 && std::abs(cm - std::round(cm)) < 1e-6))
        errors.push_back(optionError("grid-spacing", "must be a whole number of centimetres from 0.01 to 5 metres, not " + number(o.gridSpacing)));
    if (!(o.gridVerticalSpacing > 0.0 && o.gridVerticalSpacing <= 1.0))
        errors.push_back(optionError("grid-vertical-spacing", "must be above 0 and at most 1 metre, not " + number(o.gridVerticalSpacing)));
    if (!wifiModelKindFromString(o.wifiModel)) {
        std::string names;
        for (WifiModelKind kind : allWifiModelKinds()) names += (names.empty() ? "" : ", ") + std::string(toString(kind));
        errors.push_back(optionError("wifi-model", "unknown model '" + o.wifiModel + "'; known: " + names));
    }
    if (o.predictionThreshold < -128 || o.predictionThreshold > 0)
        errors.push_back(optionError("prediction-threshold", "must be -128 to 0 dBm, not " + std::to_string(o.predictionThreshold)));
    if (!(o.predictionHeight >= 0.0 && o.predictionHeight <= 10.0))
        errors.push_back(optionError("prediction-height", "must be 0 to 10 metres, not " + number(o.predictionHeight)));
    return errors;
}

// Sorted by key, as META stores them.
std::vector<std::pair<std::string, std::string>> buildParameters(const MapBuildOptions& o, bool fitted, bool corrected) {
    std::vector<std::pair<std::string, std::string>> p{
        {"clearance", number(o.clearance)},
        {"grid", o.includeGrid ? "yes" : "no"},
        {"grid-spacing", number(o.gridSpacing)},
        {"grid-vertical-spacing", number(o.gridVerticalSpacing)},
        {"max-edge", number(o.maxEdgeLength)},
        {"model-3d", o.embedGlb ? "yes" : "no"},
        {"prediction-budget", std::to_string(o.predictionBudgetBytes)},
        {"prediction-height", number(o.predictionHeight)},
        {"prediction-threshold", std::to_string(o.predictionThreshold)},
        {"producer", std::string(bundleProducer())},
        {"survey-correction", corrected ? "yes" : "no"},
        {"wifi-fit", fitted ? "fitted" : "given"},
        {"wifi-model", o.wifiModel},
    };
    std::sort(p.begin(), p.end());
    return p;
}

// Stop requests unwind the stages with WorkCancelled, caught in buildMapBundle.
class StageClock {
public:
    StageClock(MapBuildResult& result, const MapBuildProgressCallback& progress, int count, std::stop_token stop)
        : m_result(result), m_progress(progress), m_count(count), m_stop(std::move(stop)) {}

    void start(std::string_view stage) {
        m_stage = stage;
        m_start = std::chrono::steady_clock::now();
        if (m_progress) m_progress(MapBuildProgress{.stage = m_stage, .index = m_index, .count = m_count});
        if (m_stop.stop_requested()) throw WorkCancelled{};
    }
    // For the running stage's steps: reports them as intermediate progress and checks the stop.
    WorkProgress work() const {
        WorkProgress::Report report;
        if (m_progress)
            report = [this](double fraction) {
                m_progress(MapBuildProgress{
                    .stage = m_stage, .index = m_index, .count = m_count, .intermediate = true, .fraction = fraction});
            };
        return WorkProgress(std::move(report), m_stop);
    }
    void stop() {
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count();
        m_result.timings.push_back({m_stage, seconds});
        if (m_progress)
            m_progress(MapBuildProgress{
                .stage = m_stage, .index = m_index, .count = m_count, .done = true, .fraction = 1.0, .seconds = seconds});
        ++m_index;
    }

private:
    MapBuildResult& m_result;
    const MapBuildProgressCallback& m_progress;
    int m_count;
    std::stop_token m_stop;
    int m_index = 0;
    std::string m_stage;
    std::chrono::steady_clock::time_point m_start;
};

// Appends `from` and reports whether it held an error.
bool take(std::vector<Diagnostic>& into, const std::vector<Diagnostic>& from) {
    into.insert(into.end(), from.begin(), from.end());
    return hasErrors(from);
}

std::vector<PredictionPoint> meshPoints(const NavMesh& mesh, double height) {
    // A vertex belongs to the floor of the first triangle that uses it (stairs: their lower floor).
    std::vector<std::size_t> floorOf(mesh.vertices.size(), SIZE_MAX);
    for (const rt::NavTriangle& t : mesh.triangles)
        for (std::uint32_t v : t.v)
            if (floorOf[v] == SIZE_MAX) floorOf[v] = t.floor;
    std::vector<PredictionPoint> points;
    points.reserve(mesh.vertices.size());
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
        const rt::NavVertex& v = mesh.vertices[i];
        points.push_back({floorOf[i] == SIZE_MAX ? 0 : floorOf[i], {double{v.x}, double{v.y}, double{v.z} + height}});
    }
    return points;
}

std::vector<PredictionPoint> gridPoints(const NavGrid& grid, double height) {
    const rt::NavGridView view = grid.view();
    std::vector<PredictionPoint> points;
    points.reserve(grid.vertices.size());
    for (std::uint32_t v = 0; v < grid.vertices.size(); ++v) {
        const rt::NavPoint p = view.position(v);
        points.push_back({grid.vertices[v].floorIndex, {p.x, p.y, p.z + height}});
    }
    return points;
}

// The predictions within the byte budget; an info says what the cap left out.
BudgetedPredictions fitToBudget(const Building& building, const char* pointName, QuantizedPredictions predictions,
                                std::size_t budget, std::vector<Diagnostic>& diagnostics) {
    std::size_t longest = 0;
    for (std::size_t p = 0; p < predictions.pointCount; ++p)
        longest = std::max<std::size_t>(longest, predictions.pointStart[p + 1] - predictions.pointStart[p]);
    const std::size_t above = predictions.rssi.size();
    const int threshold = predictions.threshold;
    BudgetedPredictions fitted = fitPredictionsToBudget(std::move(predictions), budget);
    const QuantizedPredictions& capped = fitted.predictions;
    if (capped.maxPerPoint == 0) return fitted;
    Diagnostic d;
    d.severity = Severity::Info;
    d.code = "wifi-predictions-capped";
    d.elementId = building.id;
    d.message = "the Wi-Fi predictions above " + std::to_string(threshold) + " dBm (" + std::to_string(above) +
                " values, up to " + std::to_string(longest) + " per " + pointName + ") exceed the budget of " +
                std::to_string(budget) + " bytes: each " + pointName + " keeps its " + std::to_string(capped.maxPerPoint) +
                " strongest access points (" + std::to_string(capped.rssi.size()) + " values in " +
                std::to_string(fitted.stepDb) + " dB levels, " + std::to_string(predictionsChunkBytes(capped, fitted.stepDb)) +
                " bytes); the others read there as the mean of those left out";
    d.hint = "raise --prediction-budget (MiB, 0 for none) to keep more, or --prediction-threshold to keep only the stronger values";
    diagnostics.push_back(std::move(d));
    return fitted;
}

MapBuildResult build(const Building& building, const MapBuildOptions& options, const MapBuildProgressCallback& progress,
                     std::stop_token stop) {
    MapBuildResult result;
    if (take(result.diagnostics, checkOptions(options))) return result;
    const WifiModelKind kind = *wifiModelKindFromString(options.wifiModel);
    const bool correcting = options.surveyCorrection && (!building.references.empty() || !building.walks.empty());
    const int stageCount = 6 + (options.includeGrid ? 1 : 0) + (options.embedGlb ? 1 : 0) + (correcting ? 1 : 0);
    StageClock clock(result, progress, stageCount, std::move(stop));

    clock.start("validate");
    const bool invalid = take(result.diagnostics, validateBuilding(building));
    clock.stop();
    if (invalid) return result;

    clock.start("walkable-surface");
    const WalkableSurface surface =
        computeWalkableSurface(building, WalkableSurfaceOptions{.clearance = options.clearance}, clock.work());
    clock.stop();
    if (take(result.diagnostics, surface.diagnostics)) return result;

    clock.start("nav-mesh");
    const NavMesh mesh = buildNavMesh(building, surface, NavMeshOptions{.maxEdgeLength = options.maxEdgeLength}, clock.work());
    clock.stop();
    if (take(result.diagnostics, mesh.diagnostics)) return result;
    if (mesh.triangles.empty()) {
        Diagnostic d;
        d.code = "nav-mesh-empty";
        d.elementId = building.id;
        d.message = "the building has no walkable area: the navigation mesh is empty";
        d.hint = "add floor polygons (role add) that are not covered by walls or non-walkable rooms";
        result.diagnostics.push_back(std::move(d));
        return result;
    }

    NavGrid grid;
    if (options.includeGrid) {
        clock.start("nav-grid");
        grid = buildNavGrid(building, surface,
                            NavGridOptions{.spacing = options.gridSpacing, .verticalSpacing = options.gridVerticalSpacing},
                            clock.work());
        clock.stop();
        if (take(result.diagnostics, grid.diagnostics)) return result;
    }

    clock.start("wifi-fit");
    const WifiEnvironment environment(building);
    take(result.diagnostics, environment.diagnostics());
    const WifiModels models = prepareWifiModels(
        building, environment,
        WifiStageOptions{.kind = kind, .fitWhenMissing = options.fitWhenMissing, .empiricFallback = options.empiricFallback},
        clock.work());
    clock.stop();
    if (take(result.diagnostics, models.diagnostics)) return result;

    std::optional<SurveyCorrection> correction;
    if (correcting) {
        clock.start("survey-correction");
        correction = prepareSurveyCorrection(building, environment, models, result.diagnostics, clock.work());
        clock.stop();
    }
    const ResidualKriging* kriging = correction ? &correction->kriging : nullptr;

    clock.start("wifi-predict");
    QuantizedPredictions meshPredictions;
    QuantizedPredictions gridPredictions;
    std::vector<double> meshSigma;
    std::vector<double> gridSigma;
    {
        // The two point sets share the stage by their sizes.
        const WorkProgress predictProgress = clock.work();
        const double meshCount = static_cast<double>(mesh.vertices.size());
        const double meshShare = meshCount / (meshCount + static_cast<double>(options.includeGrid ? grid.vertices.size() : 0));
        meshPredictions = predictAtVertices(environment, models, meshPoints(mesh, options.predictionHeight),
                                            options.predictionThreshold, predictProgress.part(0.0, meshShare), kriging,
                                            &meshSigma);
        if (options.includeGrid)
            gridPredictions = predictAtVertices(environment, models, gridPoints(grid, options.predictionHeight),
                                                options.predictionThreshold, predictProgress.part(meshShare, 1.0), kriging,
                                                &gridSigma);
    }
    result.counts.meshPredictionsAboveThreshold = meshPredictions.rssi.size();
    result.counts.gridPredictionsAboveThreshold = gridPredictions.rssi.size();
    const BudgetedPredictions meshStored =
        fitToBudget(building, "mesh vertex", std::move(meshPredictions), options.predictionBudgetBytes, result.diagnostics);
    const BudgetedPredictions gridStored =
        options.includeGrid
            ? fitToBudget(building, "grid vertex", std::move(gridPredictions), options.predictionBudgetBytes, result.diagnostics)
            : BudgetedPredictions{};
    clock.stop();

    std::vector<std::byte> model3d;
    if (options.embedGlb) {
        clock.start("model-3d");
        std::vector<Diagnostic> diagnostics;
        model3d = model3dChunk(building, diagnostics);
        clock.stop();
        if (take(result.diagnostics, diagnostics)) return result;
    }

    clock.start("write");
    const WorkProgress writeProgress = clock.work();
    const int chunkCount = 7 + (options.includeGrid ? 2 : 0) + (options.embedGlb ? 1 : 0) +
                           (correction ? (options.includeGrid ? 2 : 1) : 0);
    result.parameters = buildParameters(options, models.fitted, correction.has_value());
    BundleWriter writer;
    auto add = [&](std::uint32_t id, std::uint32_t version, std::vector<std::byte> payload) {
        result.chunks.push_back({std::string(rt::fourccText(id).view()), payload.size()});
        writer.addChunk(id, version, std::move(payload));
        // The last share is the container's checksums and copy.
        writeProgress.checkpoint(0.9 * static_cast<double>(result.chunks.size()) / chunkCount);
    };
    add(rt::kChunkMetadata, rt::kChunkLayoutVersion, metadataChunk(building, result.parameters));
    add(rt::kChunkDisplay, rt::kChunkLayoutVersion, displayChunk(building));
    add(rt::kChunkNavMesh, rt::kChunkLayoutVersion, navMeshChunk(mesh, navElementsOf(building, mesh)));
    if (options.includeGrid) add(rt::kChunkNavGrid, rt::kNavGridLayoutVersion, navGridPayload(grid));
    add(rt::kChunkAccessPoints, rt::kChunkLayoutVersion, accessPointsChunk(models.accessPoints));
    add(rt::kChunkWifiMesh, rt::kPredictionLayoutVersion,
        predictionsChunk(meshStored.predictions, options.predictionHeight, meshStored.stepDb));
    if (options.includeGrid)
        add(rt::kChunkWifiGrid, rt::kPredictionLayoutVersion,
            predictionsChunk(gridStored.predictions, options.predictionHeight, gridStored.stepDb));
    if (correction) {
        add(rt::kChunkWifiSigmaMesh, rt::kChunkLayoutVersion, predictionSigmaChunk(meshSigma, correction->kriging.parameters));
        if (options.includeGrid)
            add(rt::kChunkWifiSigmaGrid, rt::kChunkLayoutVersion, predictionSigmaChunk(gridSigma, correction->kriging.parameters));
    }
    add(rt::kChunkBeacons, rt::kChunkLayoutVersion, beaconsChunk(building));
    add(rt::kChunkPlaces, rt::kChunkLayoutVersion, placesChunk(building));
    if (options.embedGlb) add(rt::kChunkModel3d, rt::kChunkLayoutVersion, std::move(model3d));
    result.bundle = writer.finish(bundleProducer());
    clock.stop();

    MapBuildCounts& c = result.counts;
    c.floors = building.floors.size();
    c.meshVertices = mesh.vertices.size();
    c.meshTriangles = mesh.triangles.size();
    c.elevatorStops = mesh.elevatorStops.size();
    c.gridVertices = grid.vertices.size();
    c.gridEdges = grid.neighbours.size() / 2;
    c.accessPoints = models.accessPoints.size();
    c.modelledAccessPoints = models.models.size();
    c.empiricAccessPoints = models.empiricFallbacks;
    c.fitted = models.fitted;
    c.surveyCorrected = correction.has_value();
    c.surveyPlaces = correction ? static_cast<std::size_t>(correction->places) : 0;
    c.meshPredictions = meshStored.predictions.rssi.size();
    c.gridPredictions = gridStored.predictions.rssi.size();
    c.meshMaxPerPoint = meshStored.predictions.maxPerPoint;
    c.gridMaxPerPoint = gridStored.predictions.maxPerPoint;
    c.beacons = building.beacons.size();
    for (const Floor& floor : building.floors) {
        c.places += floor.rooms.size() + floor.pois.size();
        c.walls += floor.walls.size();
    }
    result.ok = true;
    return result;
}

}  // namespace

std::string_view bundleProducer() { return "libfloor " FLOOR_VERSION; }

MapBuildResult buildMapBundle(const Building& building, const MapBuildOptions& options, const MapBuildProgressCallback& progress,
                              std::stop_token stop) {
    try {
        return build(building, options, progress, std::move(stop));
    } catch (const WorkCancelled&) {
        MapBuildResult cancelled;
        cancelled.cancelled = true;
        return cancelled;
    } catch (const std::exception& e) {
        // Stages report bad input as diagnostics; what reaches here is a resource limit or a bug.
        MapBuildResult failed;
        Diagnostic d;
        d.code = "build-failed";
        d.elementId = building.id;
        d.message = std::string("the build stopped: ") + e.what();
        failed.diagnostics.push_back(std::move(d));
        return failed;
    }
}

}  // namespace libfloor
