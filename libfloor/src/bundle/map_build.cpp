// SPDX-License-Identifier: GPL-3.0-or-later
#include <libfloor/bundle/map_build.hpp>

#include "bundle_chunks.hpp"
#include "model_3d_chunk.hpp"
#include "wifi_stage.hpp"

#include <libfloor/bundle/bundle_writer.hpp>
#include <libfloor/bundle/nav_grid_chunk.hpp>
#include <libfloor/bundle/prediction_chunk.hpp>
#include <libfloor/geometry/building_geometry.hpp>
#include <libfloor/io/number_format.hpp>
#include <libfloor/nav/nav_grid.hpp>
#include <libfloor/nav/nav_mesh.hpp>
#include <libfloor/nav/walkable_surface.hpp>
#include <libfloor/validate/input_limits.hpp>
#include <libfloor/validate/validate.hpp>
#include <libfloor/wifi/model_kind.hpp>
#include <libfloor/wifi/wifi_environment.hpp>
#include <libfloor/work_progress.hpp>

#include <libfloor_rt/bundle_records.hpp>
#include <libfloor_rt/map_bundle.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <functional>
#include <new>
#include <optional>

#ifndef FLOOR_VERSION
#define FLOOR_VERSION "0.0.0"
#endif

namespace libfloor {

namespace {

std::string number(double value) { return formatExact(value); }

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

// One stage of the build: its name (MapBuildStageTime::stage), whether these options run it, and
// its work, which returns false when its diagnostics stop the build.
struct BuildStage {
    std::string_view name;
    bool runs = true;
    std::function<bool()> run;
};

// One chunk of the bundle, in file order: written when `written`.
struct BundleChunk {
    std::uint32_t id = 0;
    std::uint32_t version = 0;
    bool written = true;
    std::function<std::vector<std::byte>()> payload;
};

MapBuildResult build(const Building& building, const MapBuildOptions& options, const MapBuildProgressCallback& progress,
                     std::stop_token stop) {
    MapBuildResult result;
    if (take(result.diagnostics, checkOptions(options))) return result;
    const WifiModelKind kind = *wifiModelKindFromString(options.wifiModel);
    const bool correcting = options.surveyCorrection && (!building.references.empty() || !building.walks.empty());

    // What the stages hand on to each other.
    std::optional<BuildingGeometry> geometry;
    std::optional<WalkableSurface> surface;
    std::optional<NavMesh> mesh;
    NavGrid grid;
    std::optional<WifiEnvironment> environment;
    std::optional<WifiModels> models;
    std::optional<SurveyCorrection> correction;
    BudgetedPredictions meshStored;
    BudgetedPredictions gridStored;
    std::vector<double> meshSigma;
    std::vector<double> gridSigma;
    std::vector<std::byte> model3d;
    std::optional<StageClock> clock;

    const std::vector<BuildStage> stages{
        {"validate", true,
         [&] {
             // The limits after the validator, so that they are only counted on a building that can be read through.
             if (take(result.diagnostics, validateBuilding(building))) return false;
             return !take(result.diagnostics, checkInputLimits(building, options.limits, options.maxEdgeLength));
         }},
        {"walkable-surface", true,
         [&] {
             // The walls are joined here, once: the 3D model extrudes the same footprints. The
             // surface reports none of their diagnostics, the 3D model all of them.
             const WorkProgress work = clock->work();
             geometry = computeBuildingGeometry(building, work.part(0.0, 0.05));
             surface = computeWalkableSurface(building, *geometry, WalkableSurfaceOptions{.clearance = options.clearance},
                                              work.part(0.05, 1.0));
             return !take(result.diagnostics, surface->diagnostics);
         }},
        {"nav-mesh", true,
         [&] {
             mesh = buildNavMesh(building, *surface, NavMeshOptions{.maxEdgeLength = options.maxEdgeLength}, clock->work());
             if (take(result.diagnostics, mesh->diagnostics)) return false;
             if (!mesh->triangles.empty()) return true;
             result.diagnostics.push_back(makeDiagnostic(Severity::Error, "nav-mesh-empty", building.id, {},
                                                         "the building has no walkable area: the navigation mesh is empty",
                                                         "add floor polygons (role add) that are not covered by walls or non-walkable rooms"));
             return false;
         }},
        {"nav-grid", options.includeGrid,
         [&] {
             grid = buildNavGrid(building, *surface,
                                 NavGridOptions{.spacing = options.gridSpacing, .verticalSpacing = options.gridVerticalSpacing},
                                 clock->work());
             return !take(result.diagnostics, grid.diagnostics);
         }},
        {"wifi-fit", true,
         [&] {
             environment.emplace(building);
             take(result.diagnostics, environment->diagnostics());
             models = prepareWifiModels(
                 building, *environment,
                 WifiStageOptions{.kind = kind, .fitWhenMissing = options.fitWhenMissing, .empiricFallback = options.empiricFallback},
                 clock->work());
             return !take(result.diagnostics, models->diagnostics);
         }},
        {"survey-correction", correcting,
         [&] {
             std::vector<std::pair<std::size_t, Vec2>> places;
             correction = prepareSurveyCorrection(building, *environment, *models, result.diagnostics, clock->work(), &places);
             for (const auto& [floor, p] : places)
                 result.survey.places.push_back({static_cast<std::uint16_t>(floor), p.x, p.y});
             if (correction) {
                 const KrigingHyperparameters& k = correction->kriging.parameters;
                 result.survey.corrected = true;
                 result.survey.lengthScale = k.lengthScale;
                 result.survey.signalVariance = k.signalVariance;
                 result.survey.noiseVariance = k.noiseVariance;
             }
             return true;
         }},
        {"wifi-predict", true,
         [&] {
             // Refused before any of it is computed: the work and the block buffers grow with APs x points.
             if (std::optional<Diagnostic> tooMany = checkPredictionLimit(building, models->models.size(), mesh->vertices.size(),
                                                                           grid.vertices.size(), options.includeGrid, options.limits)) {
                 result.diagnostics.push_back(std::move(*tooMany));
                 return false;
             }
             const ResidualKriging* kriging = correction ? &correction->kriging : nullptr;
             // The two point sets share the stage by their sizes.
             const WorkProgress predictProgress = clock->work();
             const double meshCount = static_cast<double>(mesh->vertices.size());
             const double meshShare = meshCount / (meshCount + static_cast<double>(options.includeGrid ? grid.vertices.size() : 0));
             QuantizedPredictions meshPredictions =
                 predictAtVertices(*environment, *models, meshPoints(*mesh, options.predictionHeight), options.predictionThreshold,
                                   predictProgress.part(0.0, meshShare), kriging, &meshSigma);
             QuantizedPredictions gridPredictions;
             if (options.includeGrid)
                 gridPredictions = predictAtVertices(*environment, *models, gridPoints(grid, options.predictionHeight),
                                                     options.predictionThreshold, predictProgress.part(meshShare, 1.0), kriging,
                                                     &gridSigma);
             result.counts.meshPredictionsAboveThreshold = meshPredictions.rssi.size();
             result.counts.gridPredictionsAboveThreshold = gridPredictions.rssi.size();
             meshStored =
                 fitToBudget(building, "mesh vertex", std::move(meshPredictions), options.predictionBudgetBytes, result.diagnostics);
             if (options.includeGrid)
                 gridStored = fitToBudget(building, "grid vertex", std::move(gridPredictions), options.predictionBudgetBytes,
                                          result.diagnostics);
             return true;
         }},
        {"model-3d", options.embedGlb,
         [&] {
             std::vector<Diagnostic> diagnostics;
             model3d = model3dChunk(building, *geometry, diagnostics);
             return !take(result.diagnostics, diagnostics);
         }},
        {"write", true,
         [&] {
             result.parameters = buildParameters(options, models->fitted, correction.has_value());
             const bool sigma = correction.has_value();
             const std::vector<BundleChunk> chunks{
                 {rt::kChunkMetadata, rt::kChunkLayoutVersion, true, [&] { return metadataChunk(building, result.parameters); }},
                 {rt::kChunkDisplay, rt::kChunkLayoutVersion, true, [&] { return displayChunk(building); }},
                 {rt::kChunkNavMesh, rt::kChunkLayoutVersion, true, [&] { return navMeshChunk(*mesh, navElementsOf(building, *mesh)); }},
                 {rt::kChunkNavGrid, rt::kNavGridLayoutVersion, options.includeGrid, [&] { return navGridChunk(grid); }},
                 {rt::kChunkAccessPoints, rt::kChunkLayoutVersion, true, [&] { return accessPointsChunk(models->accessPoints); }},
                 {rt::kChunkWifiMesh, rt::kPredictionLayoutVersion, true,
                  [&] { return predictionsChunk(meshStored.predictions, options.predictionHeight, meshStored.stepDb); }},
                 {rt::kChunkWifiGrid, rt::kPredictionLayoutVersion, options.includeGrid,
                  [&] { return predictionsChunk(gridStored.predictions, options.predictionHeight, gridStored.stepDb); }},
                 {rt::kChunkWifiSigmaMesh, rt::kChunkLayoutVersion, sigma,
                  [&] { return predictionSigmaChunk(meshSigma, correction->kriging.parameters); }},
                 {rt::kChunkWifiSigmaGrid, rt::kChunkLayoutVersion, sigma && options.includeGrid,
                  [&] { return predictionSigmaChunk(gridSigma, correction->kriging.parameters); }},
                 {rt::kChunkBeacons, rt::kChunkLayoutVersion, true, [&] { return beaconsChunk(building); }},
                 {rt::kChunkPlaces, rt::kChunkLayoutVersion, true, [&] { return placesChunk(building); }},
                 {rt::kChunkModel3d, rt::kChunkLayoutVersion, options.embedGlb, [&] { return std::move(model3d); }},
             };
             const auto chunkCount = static_cast<double>(
                 std::count_if(chunks.begin(), chunks.end(), [](const BundleChunk& c) { return c.written; }));
             const WorkProgress writeProgress = clock->work();
             BundleWriter writer;
             for (const BundleChunk& chunk : chunks) {
                 if (!chunk.written) continue;
                 std::vector<std::byte> payload = chunk.payload();
                 result.chunks.push_back({std::string(rt::fourccText(chunk.id).view()), payload.size()});
                 writer.addChunk(chunk.id, chunk.version, std::move(payload));
                 // The last share is the container's checksums and copy.
                 writeProgress.checkpoint(0.9 * static_cast<double>(result.chunks.size()) / chunkCount);
             }
             std::vector<std::byte> bundle = writer.finish(bundleProducer());
             if (std::optional<Diagnostic> tooLarge = checkBundleLimit(building, bundle.size(), options.includeGrid, options.limits)) {
                 result.diagnostics.push_back(std::move(*tooLarge));
                 return false;
             }
             result.bundle = std::move(bundle);
             return true;
         }},
    };
    clock.emplace(result, progress,
                  static_cast<int>(std::count_if(stages.begin(), stages.end(), [](const BuildStage& s) { return s.runs; })),
                  std::move(stop));
    for (const BuildStage& stage : stages) {
        if (!stage.runs) continue;
        clock->start(stage.name);
        const bool go = stage.run();
        clock->stop();
        if (!go) return result;
    }

    MapBuildCounts& c = result.counts;
    c.floors = building.floors.size();
    c.meshVertices = mesh->vertices.size();
    c.meshTriangles = mesh->triangles.size();
    c.elevatorStops = mesh->elevatorStops.size();
    c.gridVertices = grid.vertices.size();
    c.gridEdges = grid.neighbours.size() / 2;
    c.accessPoints = models->accessPoints.size();
    c.modelledAccessPoints = models->models.size();
    c.empiricAccessPoints = models->empiricFallbacks;
    c.fitted = models->fitted;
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
    } catch (const std::bad_alloc&) {
        // A memory cap (mapcompiler --max-memory) or the machine's memory: named apart, so that
        // a caller can tell it from a bug.
        MapBuildResult failed;
        failed.diagnostics.push_back(makeDiagnostic(Severity::Error, "build-out-of-memory", building.id, {}, "the build ran out of memory",
                                                    "build with a longer --max-edge, --no-grid or fewer access points, or allow more memory"));
        return failed;
    } catch (const std::exception& e) {
        // Stages report bad input as diagnostics; what reaches here is a resource limit or a bug.
        MapBuildResult failed;
        failed.diagnostics.push_back(
            makeDiagnostic(Severity::Error, "build-failed", building.id, {}, std::string("the build stopped: ") + e.what()));
        return failed;
    }
}

}  // namespace libfloor
