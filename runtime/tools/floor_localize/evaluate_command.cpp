// SPDX-License-Identifier: Apache-2.0
// floor-localize evaluate: the localizer over many recorded walks, scored against their ground
// truth, with an error budget (Wi-Fi alone, dead reckoning alone, the filter in real time and
// smoothed), as tables, JSON and plots (docs/floor-localize.md).

#include "evaluate_report.hpp"
#include "exit_code.hpp"
#include "tool_output.hpp"

#include <libfloor_rt/bundle_reader.hpp>
#include <libfloor_rt/evaluation/truth_points.hpp>
#include <libfloor_rt/evaluation/wifi_fix.hpp>
#include <libfloor_rt/localizer/localizer_map.hpp>
#include <libfloor_rt/map_bundle.hpp>
#include <libfloor_rt/plots/error_cdf_plot.hpp>
#include <libfloor_rt/plots/track_plot.hpp>

#include <CLI/CLI.hpp>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <thread>
#include <variant>
#include <vector>

namespace {

using namespace libfloor::rt;
using namespace libfloor::rt::tool;

struct EvaluateOptions {
    std::string bundle;
    std::vector<std::string> logs;
    std::string format = "auto";
    std::string smooth = "none";
    std::size_t lag = 10;
    std::string json;
    std::string plots;
    unsigned threads = 0;
    std::size_t particles = 5000;
    double wifiSigma = LocalizerConfig{}.wifiSigmaDb;
    double wifiUnheard = LocalizerConfig{}.wifiUnheardDbm;
    double wifiExponent = LocalizerConfig{}.wifiLikelihoodExponent;
    std::uint64_t seed = 1;
    std::string start = "unknown";
    std::vector<std::string> disable;
};

// What every worker reads; nothing in it changes while they run.
struct Context {
    const MapBundle& bundle;
    const LocalizerMap& map;
    const EvaluateOptions& options;
    LocalizerConfig config;
    SmoothingRequest smoothing;
};

// Runs work(i) for i < count on `threads` workers, each taking the next index when it is done.
template <typename Work>
void forEachInParallel(std::size_t count, unsigned threads, const Work& work) {
    std::atomic<std::size_t> next{0};
    const auto worker = [&] {
        for (std::size_t i = next++; i < count; i = next++) work(i);
    };
    std::vector<std::thread> pool;
    for (unsigned t = 1; t < threads && t < count; ++t) pool.emplace_back(worker);
    worker();
    for (std::thread& t : pool) t.join();
}

std::string floorList(const BundleMetadata& metadata) {
    std::string list;
    for (const BundleFloor& f : metadata.floors) list += (list.empty() ? "" : ", ") + (f.name.empty() ? f.id : f.name);
    return list;
}

// A log read and its ground truth in plan metres and bundle floor indices, or why it cannot be
// evaluated (the error names the file).
struct WalkInput {
    std::string error;
    LogReadResult read;
    LogFormat format = LogFormat::Native;
    std::vector<TruthPoint> truth;
};

WalkInput readWalk(const std::string& path, const Context& c) {
    WalkInput in;
    std::optional<LogFormat> format;
    if (c.options.format != "auto") format = logFormatFromName(c.options.format);
    in.read = readSensorLogFile(path, format);
    if (!in.read.ok()) {
        in.error = in.read.error;
        return in;
    }
    in.format = format ? *format : detectLogFormatOfFile(path).value_or(LogFormat::Native);
    const TruthFloorNumbering numbering = truthFloorNumberingOf(in.format);
    const TruthPoints truth = truthPointsOf(groundTruthOf(in.read.log), truthFloorIndices(c.bundle.metadata(), numbering), c.map.geo);
    if (!truth.unknownFloors.empty()) {
        std::string floors;
        for (const int f : truth.unknownFloors) floors += (floors.empty() ? "" : ", ") + std::to_string(f);
        in.error = path + ": ground truth on floor " + floors +
                   (numbering == TruthFloorNumbering::FloorName ? " (numbered by name: F1 = 0, B1 = -1)" : " (bundle floor index)") +
                   ", which bundle " + c.options.bundle + " does not have (its floors: " + floorList(c.bundle.metadata()) + ")";
        return in;
    }
    if (truth.withoutGeoreference > 0) {
        in.error = path + ": " + std::to_string(truth.withoutGeoreference) +
                   " ground-truth points are WGS-84 but bundle " + c.options.bundle + " has no georeference to place them";
        return in;
    }
    in.truth = truth.points;
    if (c.options.start == "true" && !in.truth.empty() && !in.truth.front().floor)
        in.error = path + ": --start true needs the floor of the first ground-truth point, and it has none";
    return in;
}

std::size_t wifiScansOf(const SensorEventLog& log) {
    std::size_t n = 0;
    for (const SensorEvent& e : log.events) n += std::holds_alternative<WifiScanEvent>(e);
    return n;
}

ScoredTrack scored(ReplayedTrack replay, const WalkResult& w, std::int64_t startMs) {
    ScoredTrack t;
    t.replay = std::move(replay);
    t.score = scoreWalk(t.replay.track, w.truth, startMs, startMs + w.durationMs);
    return t;
}

// Everything measured on one walk. `error` set when it cannot be evaluated.
WalkResult evaluateWalk(const std::string& path, const Context& c, std::string& error) {
    WalkResult w;
    w.path = path;
    w.name = std::filesystem::path(path).filename().string();
    WalkInput in = readWalk(path, c);
    if (!in.error.empty()) {
        error = in.error;
        return w;
    }
    const SensorEventLog& log = in.read.log;
    w.format = in.format;
    w.events = log.events.size();
    w.skippedLines = in.read.stats.skippedLines;
    const std::int64_t startMs = log.events.empty() ? 0 : timeOf(log.events.front()).tMs;
    w.durationMs = log.events.empty() ? 0 : timeOf(log.events.back()).tMs - startMs;
    w.truth = std::move(in.truth);
    if (!w.hasTruth()) return w;  // listed as "no truth", not replayed

    std::optional<KnownStart> start;
    if (c.options.start == "true") start = KnownStart{w.truth.front().x, w.truth.front().y, *w.truth.front().floor};
    ReplayedTrack realTime = replayTrack(c.map, log, c.config, start);
    if (realTime.status != Status::Ok) {
        error = path + ": " + realTime.detail;
        return w;
    }
    w.realTime = scored(std::move(realTime), w, startMs);
    if (c.smoothing.mode != SmoothingMode::None) {
        ReplayedTrack smoothed = smoothedTrackOf(c.smoothing, c.map, log, c.config, start);
        if (smoothed.status != Status::Ok) {
            error = path + ": smoothing: " + smoothed.detail;
            return w;
        }
        w.smoothed = scored(std::move(smoothed), w, startMs);
    }

    const std::vector<WifiFix> fixes = wifiFixesOf(c.map, log, c.config);
    w.wifiScans = wifiScansOf(log);
    w.wifiFixes = fixes.size();
    w.wifiAlone = scoreWalk(trackOf(fixes), w.truth, startMs, startMs + w.durationMs);

    w.pdrTrack = runPdr(log);
    w.pdr = evaluatePdr(w.pdrTrack, groundTruthOf(log));
    return w;
}

bool makePlotFolder(const std::string& dir, std::string& error) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec || !std::filesystem::is_directory(dir, ec)) {
        error = "cannot create the plot folder " + dir + (ec ? ": " + ec.message() : ": a file is in the way");
        return false;
    }
    return true;
}

// Plot files: "error-cdf.svg" and "walk-<log file stem>.svg" (a repeated stem gets "-2", "-3").
bool writePlots(const Evaluation& e, const MapBundle& bundle, const std::string& dir, std::string& error) {
    const std::filesystem::path folder(dir);
    std::vector<ErrorCdfSeries> series(e.settings.smoothing.mode == SmoothingMode::None ? 2 : 3);
    series[0].label = "filter, real time";
    series.back().label = "Wi-Fi alone";
    if (series.size() == 3) series[1].label = "filter, smoothed";
    std::vector<std::string> floorNames;
    for (const BundleFloor& f : bundle.metadata().floors) floorNames.push_back(f.name.empty() ? f.id : f.name);
    std::map<std::string, int> stems;
    for (const WalkResult& w : e.walks) {
        if (!w.hasTruth()) continue;
        for (const PointError& p : w.realTime.score.evaluation.points) series[0].errorsM.push_back(p.errorM);
        if (w.smoothed)
            for (const PointError& p : w.smoothed->score.evaluation.points) series[1].errorsM.push_back(p.errorM);
        for (const PointError& p : w.wifiAlone.evaluation.points) series.back().errorsM.push_back(p.errorM);

        const std::string stem = std::filesystem::path(w.path).stem().string();
        const int n = ++stems[stem];
        const std::string file = "walk-" + stem + (n > 1 ? "-" + std::to_string(n) : "") + ".svg";
        TrackPlotInput plot;
        plot.display = &bundle.display();
        plot.floorNames = floorNames;
        plot.track = w.realTime.replay.track;
        plot.truth = w.truth;
        plot.evaluation = &w.realTime.score.evaluation;
        plot.title = "floor-localize evaluate: " + w.name + " (real time) on " + bundle.metadata().buildingId;
        if (!saveAtomically((folder / file).string(), trackPlotSvg(plot), error)) return false;
    }
    const auto scored = std::count_if(e.walks.begin(), e.walks.end(), [](const WalkResult& w) { return w.hasTruth(); });
    const std::string title =
        "horizontal error at the truth points of " + std::to_string(scored) + " walks on " + bundle.metadata().buildingId;
    return saveAtomically((folder / "error-cdf.svg").string(), errorCdfSvg(series, title), error);
}

ExitCode runEvaluateCommand(const EvaluateOptions& o) {
    const char* me = "floor-localize evaluate";
    BundleFile file;
    MapBundle bundle;
    if (const ExitCode rc = tool::openBundle(me, o.bundle, file, bundle); rc != ExitCode::Ok) return rc;
    const LocalizerMap map = localizerMapOf(bundle);
    if (const std::string problem = checkLocalizerMap(map); !problem.empty()) {
        std::fprintf(stderr, "%s: %s: %s\n", me, o.bundle.c_str(), problem.c_str());
        return ExitCode::InvalidInput;
    }
    Context c{bundle, map, o, {}, {}};
    c.config.particleCount = o.particles;
    c.config.seed = o.seed;
    c.config.wifiSigmaDb = o.wifiSigma;
    c.config.wifiUnheardDbm = o.wifiUnheard;
    c.config.wifiLikelihoodExponent = o.wifiExponent;
    c.config.threads = 1;  // the workers run walks in parallel; each filter runs on one thread
    tool::applyDisable(o.disable, c.config);
    c.smoothing.mode = smoothingModeFromName(o.smooth).value_or(SmoothingMode::None);
    c.smoothing.lag = o.lag;
    const unsigned threads = o.threads > 0 ? o.threads : std::max(1u, std::thread::hardware_concurrency());

    // First the plot folder, every log read and its ground truth placed, so that a bad argument
    // fails the command before the long part.
    std::string error;
    if (!o.plots.empty() && !makePlotFolder(o.plots, error)) {
        std::fprintf(stderr, "%s: %s\n", me, error.c_str());
        return ExitCode::OutputError;
    }
    std::vector<std::string> errors(o.logs.size());
    forEachInParallel(o.logs.size(), threads, [&](std::size_t i) { errors[i] = readWalk(o.logs[i], c).error; });
    bool failed = false;
    for (const std::string& e : errors) {
        if (e.empty()) continue;
        std::fprintf(stderr, "%s: %s\n", me, e.c_str());
        failed = true;
    }
    if (failed) return ExitCode::InvalidInput;

    Evaluation evaluation;
    evaluation.settings = {o.bundle, bundle.metadata().buildingId, bundle.metadata().floors.size(), o.format, o.particles, o.seed,
                           o.start == "true", c.smoothing};
    evaluation.walks.resize(o.logs.size());
    forEachInParallel(o.logs.size(), threads, [&](std::size_t i) { evaluation.walks[i] = evaluateWalk(o.logs[i], c, errors[i]); });
    for (const std::string& e : errors) {
        if (e.empty()) continue;
        std::fprintf(stderr, "%s: %s\n", me, e.c_str());
        failed = true;
    }
    if (failed) return ExitCode::InvalidInput;

    if (!o.json.empty() && !saveAtomically(o.json, evaluationJson(evaluation), error)) {
        std::fprintf(stderr, "%s: %s\n", me, error.c_str());
        return ExitCode::OutputError;
    }
    if (!o.plots.empty() && !writePlots(evaluation, bundle, o.plots, error)) {
        std::fprintf(stderr, "%s: %s\n", me, error.c_str());
        return ExitCode::OutputError;
    }
    std::fputs(evaluationText(evaluation).c_str(), stdout);
    return ExitCode::Ok;
}

}  // namespace

void addEvaluateCommand(CLI::App& app) {
    auto options = std::make_shared<EvaluateOptions>();
    CLI::App* cmd = app.add_subcommand("evaluate", "The localizer over many recorded walks: accuracy against ground truth and an error budget");
    cmd->add_option("--bundle", options->bundle, "Map bundle (.floorbundle)")->required()->check(CLI::ExistingFile);
    cmd->add_option("logs", options->logs, "Sensor log files (ILC walks, IPIN or native logs with ground truth)")->required();
    cmd->add_option("--format", options->format, "Log format: auto, native, ilc or ipin")
        ->check(CLI::IsMember({"auto", "native", "ilc", "ipin"}));
    cmd->add_option("--smooth", options->smooth,
                    "Smoothed track beside the real-time one: none, fixed-lag or full (forward-backward over the whole log)")
        ->check(CLI::IsMember({"none", "fixed-lag", "full"}));
    cmd->add_option("--lag", options->lag, "Fixed-lag smoothing: lag in filter updates")->check(CLI::Range(1, 1000));
    cmd->add_option("--json", options->json, "Write every figure as JSON to this file");
    cmd->add_option("--plots", options->plots, "Write SVG plots into this folder (error CDF, one plot per walk)");
    cmd->add_option("--threads", options->threads, "Walks evaluated in parallel (0: one per core)")->check(CLI::Range(0, 256));
    cmd->add_option("--particles", options->particles, "Number of particles")->check(CLI::Range(1, 1000000));
    cmd->add_option("--seed", options->seed, "Random seed (the same for every walk)");
    cmd->add_option("--wifi-sigma", options->wifiSigma, "σ of the Wi-Fi likelihood per access point, dB")
        ->check(CLI::Range(0.5, 50.0))
        ->capture_default_str();
    cmd->add_option("--wifi-unheard", options->wifiUnheard,
                    "An access point the map predicts above this many dBm but the scan did not hear counts as a "
                    "reading at it (-200: off)")
        ->check(CLI::Range(-200.0, 0.0))
        ->capture_default_str();
    cmd->add_option("--wifi-exponent", options->wifiExponent,
                    "While tracking, each scan's Wi-Fi likelihood is raised to this power (1: every scan fully)")
        ->check(CLI::Range(0.05, 1.0))
        ->capture_default_str();
    cmd->add_option("--disable", options->disable, tool::kDisableHelp)
        ->allow_extra_args(false)  // one comma-separated list, so that the logs after it stay logs
        ->delimiter(',')
        ->check(CLI::IsMember(tool::disableChoices()));
    cmd->add_option("--start", options->start, "Start: unknown (uniform over every floor) or true (at the first ground-truth point)")
        ->check(CLI::IsMember({"unknown", "true"}));
    cmd->callback([options]() {
        const libfloor::rt::tool::ExitCode rc = runEvaluateCommand(*options);
        if (rc != libfloor::rt::tool::ExitCode::Ok) throw CLI::RuntimeError(libfloor::rt::tool::toInt(rc));
    });
}
