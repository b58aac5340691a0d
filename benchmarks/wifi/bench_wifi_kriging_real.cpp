// SPDX-License-Identifier: GPL-3.0-or-later
// The survey correction (residual kriging) on the real mall survey (../shared/data/msilc-site1):
// models fitted to every second walk of F1 and F2 (sorted by file name, indices 0, 2, 4, ...),
// the correction learnt from the same walks, both scored on the other walks. Prints the
// held-out RMSE with and without the correction, the chosen hyperparameters, the time and
// memory of each step, and with `build` the map build of the training building (no grid) with
// the correction on and off: stage times and bundle sizes.
//
//   bench_wifi_kriging_real [MODEL] [MIN_READINGS] [CACHE_DIR] [build]
//
// MODEL defaults to ldc-per-floor-inside (fitted with the prior of 10 dB², the training walks'
// offsets removed, 120 candidates per floor, 120 evaluations: the set-up of
// test_wifi_real_data); MIN_READINGS (30) of the training readings make a BSSID an access point.
// The fitted building is kept in CACHE_DIR (default /tmp) and reused by later runs.
// Experiments of docs/wifi-models.md: FLOOR_KRIGING_NO_CENSORING=1 leaves the non-detections
// out, FLOOR_KRIGING_WEIGH=1 weighs them by the cross-validated ρ, FLOOR_KRIGING_LEVEL=-90 sets
// the detection level, FLOOR_KRIGING_FRESH_ONLY=1 drops the walks' cached readings (the
// import's default; docs/localizer.md "Real data").

#include "common/process_memory.hpp"

#include <libfloor/bundle/map_build.hpp>
#include <libfloor/import/ilc_import.hpp>
#include <libfloor/io/floorplan_json.hpp>
#include <libfloor/model/references.hpp>
#include <libfloor/wifi/fit_report.hpp>
#include <libfloor/wifi/observations.hpp>
#include <libfloor/wifi/residual_kriging.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace {

using namespace libfloor;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

double rmse(const ResidualStats& s) { return s.count > 0 ? std::sqrt(s.sumSquared / s.count) : NAN; }

}  // namespace

int main(int argc, char** argv) {
    const fs::path site = fs::path(FLOOR_SOURCE_DIR) / ".." / "shared" / "data" / "msilc-site1";
    if (!fs::exists(site)) {
        std::printf("skipped: the real data %s is not there\n", site.string().c_str());
        return 0;
    }
    const std::string modelName = argc > 1 ? argv[1] : "ldc-per-floor-inside";
    const int minReadings = argc > 2 ? std::atoi(argv[2]) : 30;
    const fs::path cacheDir = argc > 3 ? fs::path(argv[3]) : fs::path("/tmp");
    const bool build = argc > 4 && std::string(argv[4]) == "build";
    const std::optional<WifiModelKind> kind = wifiModelKindFromString(modelName);
    if (!kind) {
        std::printf("unknown model %s\n", modelName.c_str());
        return 1;
    }

    std::vector<std::string> floors;
    std::vector<std::string> walks;
    std::set<std::string> testWalks;
    for (const char* name : {"B1", "F1", "F2", "F3", "F4"}) {
        floors.push_back((site / name).string());
        const fs::path paths = site / name / "path_data_files";
        if (!fs::exists(paths)) continue;
        std::vector<std::string> files;
        for (const auto& entry : fs::directory_iterator(paths))
            if (entry.path().extension() == ".txt") files.push_back(entry.path().string());
        std::sort(files.begin(), files.end());
        for (std::size_t i = 0; i < files.size(); ++i)
            if (i % 2 == 1) testWalks.insert("walk-" + fs::path(files[i]).stem().string());
        walks.insert(walks.end(), files.begin(), files.end());
    }
    ImportResult layout = importIlcLayout(floors);
    if (!layout.building) return 1;
    // Every reading as the file lists it (the set-up of test_wifi_real_data and docs/wifi-models.md);
    // FLOOR_KRIGING_FRESH_ONLY=1: the import's default, cached readings (heard > 2 s before their
    // scan) dropped, as the localizer reads scans.
    const bool freshOnly = std::getenv("FLOOR_KRIGING_FRESH_ONLY") != nullptr;
    IlcWalkOptions walkOptions;
    if (!freshOnly) walkOptions.maxReadingAgeMs = 0;
    ImportResult imported = importIlcWalks(std::move(*layout.building), walks, walkOptions);
    if (!imported.building) return 1;
    Building building = std::move(*imported.building);
    ReferenceSplit split;
    for (ReferenceSample& s : collectReferenceSamples(building))
        (testWalks.contains(s.sourceId) ? split.test : split.training).push_back(std::move(s));
    split.testSources.assign(testWalks.begin(), testWalks.end());

    const fs::path cache = cacheDir / ("kriging-site1-" + modelName + "-" + std::to_string(minReadings) + (freshOnly ? "-fresh" : "") +
                                       ".floorplan.json");
    if (fs::exists(cache)) {
        LoadResult loaded = loadFloorplan(cache.string());
        if (!loaded.building) return 1;
        building.accessPoints = loaded.building->accessPoints;
        std::printf("models read from %s\n", cache.string().c_str());
    } else {
        const int added = addAccessPointsForUnknownBssids(building, split.training, minReadings);
        WifiFitRequest request;
        request.kinds = {*kind};
        request.fit.minObservations = minReadings;
        request.fit.ridge = 10.0;
        request.fit.candidatesPerFloor = 120;
        request.fit.maxEvaluations = 120;
        request.fit.refinedStarts = 3;
        request.removeSourceOffsets = true;
        const auto start = Clock::now();
        const WifiFitReport report = fitWifiModels(building, split, request);
        std::printf("%d access points; %s fitted in %.1f s\n%s", added, modelName.c_str(), secondsSince(start),
                    formatRmseTable(report).c_str());
        Building out = building;
        out.walks.clear();
        saveFloorplan(out, cache.string());
    }

    const WifiEnvironment environment(building);
    std::vector<Diagnostic> diagnostics;
    const ObservationSet training = collectObservations(environment, building, split.training, diagnostics);
    const ObservationSet test = collectObservations(environment, building, split.test, diagnostics);
    std::vector<AccessPointModel> models;
    std::vector<std::size_t> readingsOf;
    for (std::size_t i = 0; i < building.accessPoints.size(); ++i) {
        std::vector<Diagnostic> ignored;
        if (auto m = compileAccessPointModel(environment, building, i, *kind, ignored)) {
            models.push_back(std::move(*m));
            readingsOf.push_back(i);
        }
    }
    std::printf("%zu modelled access points, %zu training places, %zu test places\n", models.size(), training.places.size(),
                test.places.size());

    ResidualKrigingOptions options;
    if (std::getenv("FLOOR_KRIGING_NO_CENSORING")) options.censoredNonDetections = false;
    if (std::getenv("FLOOR_KRIGING_WEIGH")) options.weighNonDetections = true;
    if (const char* l = std::getenv("FLOOR_KRIGING_LEVEL")) options.detectionLevel = std::atof(l);
    auto start = Clock::now();
    const SurveyResiduals residuals = collectSurveyResiduals(environment, models, readingsOf, training, options);
    const double collectSeconds = secondsSince(start);
    start = Clock::now();
    const std::optional<KrigingSelection> selection = selectKrigingHyperparameters(residuals, options);
    const double selectSeconds = secondsSince(start);
    if (!selection) {
        std::printf("nothing to learn from\n");
        return 1;
    }
    start = Clock::now();
    const ResidualKriging kriging = fitResidualKriging(residuals, selection->parameters, options);
    const double fitSeconds = secondsSince(start);
    std::size_t bytes = 0;
    for (const FloorKriging& f : kriging.floors) {
        bytes += (f.weights.size() + f.inverse.size()) * sizeof(double) + f.positions.size() * sizeof(Vec2);
        std::printf("floor %s: %zu places, %zu access points with a correction\n", environment.floorId(f.floor).c_str(),
                    f.positions.size(), f.models.size());
    }
    const KrigingHyperparameters& p = kriging.parameters;
    std::printf("residuals: %d readings, %d censored non-detections (level %.0f dBm)\n", residuals.detected, residuals.censored,
                options.detectionLevel);
    std::printf("hyperparameters (%d candidates, leave-one-walk-out on the training walks): length scale %.2f m, "
                "sigma_f %.2f dB, sigma_n %.2f dB, sigma far %.2f dB, rho %.2f; CV RMSE %.2f dB corrected, %.2f dB model alone\n",
                selection->candidates, p.lengthScale, std::sqrt(p.signalVariance), std::sqrt(p.noiseVariance),
                kriging.priorSigma(), p.nonDetectionWeight, selection->crossValidatedRmse, selection->uncorrectedRmse);
    std::printf("time: residuals %.2f s, hyperparameters %.2f s, fit %.2f s; the fitted correction holds %.1f MiB\n",
                collectSeconds, selectSeconds, fitSeconds, static_cast<double>(bytes) / (1024.0 * 1024.0));

    const CorrectedScore alone = scorePredictions(environment, models, readingsOf, test, nullptr, options.detectionLevel);
    start = Clock::now();
    const CorrectedScore corrected = scorePredictions(environment, models, readingsOf, test, &kriging, options.detectionLevel);
    const double scoreSeconds = secondsSince(start);
    std::printf("held-out walks (%d readings): %.2f dB model alone, %.2f dB corrected\n", alone.detected.count,
                rmse(alone.detected), rmse(corrected.detected));
    std::printf("  with the %d held-out non-detections (error: how far above the level): %.2f dB model alone, %.2f dB corrected\n",
                alone.withNonDetections.count - alone.detected.count, rmse(alone.withNonDetections),
                rmse(corrected.withNonDetections));
    std::printf("  (scoring with the correction: %.2f s for %zu places)\n", scoreSeconds, test.places.size());

    // Where the held-out error is: by the distance from the held-out place to the nearest
    // training place on its floor, the model alone, corrected, and the mean of the training
    // readings of the same access point within 3 m (where there are any).
    {
        std::vector<PredictionPoint> testPoints;
        for (const ObservationPlace& pl : test.places) testPoints.push_back({pl.floor, pl.position});
        std::vector<double> model = predictAtPoints(environment, models, testPoints);
        std::vector<double> fixed = model;
        const std::vector<double> testSigma = applyResidualKriging(kriging, testPoints, fixed);
        std::vector<double> nearest(test.places.size(), 1e9);
        for (std::size_t t = 0; t < test.places.size(); ++t)
            for (const ObservationPlace& tr : training.places)
                if (tr.floor == test.places[t].floor)
                    nearest[t] = std::min(nearest[t], distance(xy(tr.position), xy(test.places[t].position)));
        const double edges[] = {0, 2, 5, 10, 20, 1e9};
        ResidualStats byModel[5], byFixed[5], local[5], localModel[5], localFixed[5], standardized[5];
        double sigmaSum[5] = {};
        std::map<std::string, std::pair<double, int>> walkOffset;
        for (std::size_t m = 0; m < models.size(); ++m) {
            const auto& trainReadings = training.readings[readingsOf[m]];
            for (const ApReading& r : test.readings[readingsOf[m]]) {
                const double v = model[r.place * models.size() + m];
                if (std::isnan(v)) continue;
                const double c = fixed[r.place * models.size() + m];
                int bin = 0;
                while (nearest[r.place] >= edges[bin + 1]) ++bin;
                byModel[bin].sumSquared += (r.rssi - v) * (r.rssi - v);
                ++byModel[bin].count;
                byFixed[bin].sumSquared += (r.rssi - c) * (r.rssi - c);
                ++byFixed[bin].count;
                standardized[bin].sumSquared += std::pow((r.rssi - c) / testSigma[r.place], 2);
                ++standardized[bin].count;
                sigmaSum[bin] += testSigma[r.place];
                auto& [so, sn] = walkOffset[test.places[r.place].sourceId];
                so += r.rssi - c;
                ++sn;
                double sum = 0.0;
                int n = 0;
                for (const ApReading& q : trainReadings) {
                    const ObservationPlace& tp = training.places[q.place];
                    if (tp.floor == test.places[r.place].floor && distance(xy(tp.position), xy(test.places[r.place].position)) < 3.0) {
                        sum += q.rssi;
                        ++n;
                    }
                }
                if (n > 0) {
                    const double e = r.rssi - sum / n;
                    local[bin].sumSquared += e * e;
                    ++local[bin].count;
                    localModel[bin].sumSquared += (r.rssi - v) * (r.rssi - v);
                    ++localModel[bin].count;
                    localFixed[bin].sumSquared += (r.rssi - c) * (r.rssi - c);
                    ++localFixed[bin].count;
                }
            }
        }
        std::printf("held-out error by distance to the nearest training place:\n  distance   readings  model  corrected  mean sigma  "
                    "RMS error/sigma | with training readings of the AP within 3 m: readings  their mean  model  corrected\n");
        for (int b = 0; b < 5; ++b)
            std::printf("  %4.0f-%-4.0f %9d %6.2f %10.2f %11.2f %16.2f | %9d %10.2f %6.2f %10.2f\n", edges[b],
                        std::min(edges[b + 1], 999.0), byModel[b].count, rmse(byModel[b]), rmse(byFixed[b]),
                        sigmaSum[b] / std::max(1, byFixed[b].count), rmse(standardized[b]), local[b].count, rmse(local[b]),
                        rmse(localModel[b]), rmse(localFixed[b]));
        ResidualStats withoutOffsets;
        for (std::size_t m = 0; m < models.size(); ++m)
            for (const ApReading& r : test.readings[readingsOf[m]]) {
                const double c = fixed[r.place * models.size() + m];
                if (std::isnan(c)) continue;
                const auto& [so, sn] = walkOffset[test.places[r.place].sourceId];
                const double e = r.rssi - c - so / sn;
                withoutOffsets.sumSquared += e * e;
                ++withoutOffsets.count;
            }
        std::printf("corrected, each held-out walk's own mean residual removed (an oracle): %.2f dB\n", rmse(withoutOffsets));
    }

    // Prediction speed on a dense set of points over the surveyed floors: 0.5 m apart.
    std::vector<PredictionPoint> points;
    for (const FloorKriging& f : kriging.floors) {
        const Box3& box = environment.bounds();
        for (double y = box.min.y; y <= box.max.y; y += 0.5)
            for (double x = box.min.x; x <= box.max.x; x += 0.5)
                if (environment.floorArea(f.floor).contains({x, y}))
                    points.push_back({f.floor, {x, y, environment.floorElevation(f.floor) + 1.2}});
    }
    std::vector<double> values(points.size() * models.size(), -80.0);
    start = Clock::now();
    const std::vector<double> sigma = applyResidualKriging(kriging, points, values);
    const double applySeconds = secondsSince(start);
    std::size_t touched = 0;
    for (double s : sigma) touched += s < kriging.priorSigma() ? 1 : 0;
    std::printf("correction at %zu points 0.5 m apart on the surveyed floors x %zu access points: %.2f s (%.1f us a point), "
                "%zu points within reach of the survey\n",
                points.size(), models.size(), applySeconds, 1e6 * applySeconds / static_cast<double>(points.size()), touched);
    std::printf("peak resident memory so far: %.0f MiB\n", bench::peakResidentMiB());

    if (build) {
        Building trained = building;
        std::erase_if(trained.walks, [&](const ReferenceWalk& w) { return testWalks.contains(w.id); });
        for (const bool on : {false, true}) {
            MapBuildOptions o;
            o.includeGrid = false;
            o.wifiModel = modelName;
            o.predictionThreshold = -95;
            o.surveyCorrection = on;
            const auto buildStart = Clock::now();
            const MapBuildResult result = buildMapBundle(trained, o);
            const double total = secondsSince(buildStart);
            std::printf("build, survey correction %s: %s, %zu bytes, %.1f s", on ? "on" : "off", result.ok ? "ok" : "FAILED",
                        result.bundle.size(), total);
            for (const MapBuildStageTime& t : result.timings) std::printf("; %s %.2f s", t.stage.c_str(), t.seconds);
            std::printf("\n  chunks:");
            for (const MapBuildChunkSize& c : result.chunks) std::printf(" %s %zu", c.id.c_str(), c.bytes);
            std::printf("\n  %zu mesh vertices, %zu mesh values; peak resident memory %.0f MiB\n", result.counts.meshVertices,
                        result.counts.meshPredictions, bench::peakResidentMiB());
            for (const Diagnostic& d : result.diagnostics)
                if (d.code.starts_with("wifi-survey")) std::printf("  %s\n", d.message.c_str());
        }
    }
    return 0;
}
