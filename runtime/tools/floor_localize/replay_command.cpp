// SPDX-License-Identifier: Apache-2.0
// floor-localize replay: the particle filter on a map bundle over a recorded sensor log; writes
// the track as CSV, and where the log has ground truth scores it and plots it
// (docs/floor-localize.md, docs/localizer.md).

#include <libfloor_rt/bundle_reader.hpp>
#include <libfloor_rt/evaluation/track_evaluation.hpp>
#include <libfloor_rt/evaluation/truth_points.hpp>
#include <libfloor_rt/localizer/localizer.hpp>
#include <libfloor_rt/logs/sensor_log_file.hpp>
#include <libfloor_rt/map_bundle.hpp>
#include <libfloor_rt/number_format.hpp>
#include <libfloor_rt/plots/track_plot.hpp>
#include <libfloor_rt/sensors/angles.hpp>

#include "exit_code.hpp"
#include "tool_output.hpp"

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <system_error>
#include <vector>

namespace {

using libfloor::rt::tool::ExitCode;

using libfloor::rt::tool::jsonString;
using libfloor::rt::tool::saveAtomically;

using namespace libfloor::rt;

struct ReplayOptions {
    std::string bundle;
    std::string log;
    std::string format = "auto";
    std::vector<double> start;
    std::uint64_t seed = 1;
    std::size_t particles = 5000;
    unsigned threads = 1;
    std::string estimator = "cluster";
    std::string transition = "mesh";
    std::size_t smoothLag = 0;
    std::string smooth = "off";
    std::size_t smoothingParticles = 1000;
    std::string truthFloors = "auto";
    std::vector<std::string> disable;
    double wifiSigma = LocalizerConfig{}.wifiSigmaDb;
    double wifiCap = LocalizerConfig{}.wifiOutlierCap;
    double wifiEffectiveAps = LocalizerConfig{}.wifiEffectiveAps;
    double wifiUnheard = LocalizerConfig{}.wifiUnheardDbm;
    double wifiExponent = LocalizerConfig{}.wifiLikelihoodExponent;
    double wifiReseed = 0.02;
    std::string output;
    std::string plot;
    bool json = false;
};

struct Row {
    PositionEstimate estimate;
    UpdateReport report;
};

std::string smoothingJson(const ReplayOptions& o, const SmoothedTrack& smoothed) {
    if (o.smooth == "full")
        return "{\"kind\": \"full\", \"particles_per_update\": " + std::to_string(o.smoothingParticles) +
               ", \"restarts\": " + std::to_string(smoothed.stats.restarts) + "}";
    if (o.smoothLag > 0) return "{\"kind\": \"fixed-lag\", \"lag\": " + std::to_string(o.smoothLag) + "}";
    return "null";
}

std::string csvOf(const std::vector<Row>& rows) {
    std::string csv = "t_ms,x,y,z,floor,heading_deg,sigma_m,floor_probability,ess,lost,wifi_used,wifi_best_rms_db,compass_deg,resampled,blocked\n";
    char line[256];
    for (const Row& r : rows) {
        const PositionEstimate& e = r.estimate;
        std::snprintf(line, sizeof line, "%lld,%.3f,%.3f,%.3f,%d,%.1f,%.3f,%.3f,%.0f,%d,%d,%.1f,%s,%d,%zu\n", static_cast<long long>(e.tMs),
                      e.x, e.y, e.z, e.floor, e.heading * kRadToDeg, e.sigmaM, e.floorProbability, e.effectiveSampleSize,
                      e.lost ? 1 : 0, r.report.wifiUsed ? 1 : 0, r.report.wifiUsed ? r.report.wifiBestRmsDb : 0.0,
                      r.report.compassUsed ? std::to_string(std::lround(r.report.compassHeading * kRadToDeg)).c_str() : "",
                      r.report.resampled ? 1 : 0, r.report.blocked);
        csv += line;
    }
    return csv;
}

ExitCode runReplayCommand(const ReplayOptions& o) {
    const char* me = "floor-localize replay";
    BundleFile file;
    MapBundle bundle;
    if (const ExitCode rc = tool::openBundle(me, o.bundle, file, bundle); rc != ExitCode::Ok) return rc;
    std::optional<LogFormat> format;
    if (o.format != "auto") format = logFormatFromName(o.format);
    const LogReadResult read = readSensorLogFile(o.log, format);
    if (!read.ok()) {
        std::fprintf(stderr, "%s: %s\n", me, read.error.c_str());
        return ExitCode::InvalidInput;
    }

    const LocalizerMap map = localizerMapOf(bundle);
    LocalizerConfig config;
    config.seed = o.seed;
    config.particleCount = o.particles;
    config.threads = o.threads;
    config.estimator = o.estimator == "mean" ? EstimatorKind::WeightedMean : EstimatorKind::BestCluster;
    config.transition = o.transition == "grid" ? TransitionModel::GridRandomWalk : TransitionModel::Mesh;
    config.smoothingLag = o.smoothLag;
    const bool smoothFull = o.smooth == "full";
    if (smoothFull && o.smoothLag > 0) {
        std::fprintf(stderr, "%s: --smooth full and --smooth-lag %zu both ask for smoothing: choose one\n", me, o.smoothLag);
        return ExitCode::UsageError;
    }
    if (smoothFull && o.transition != "mesh") {
        std::fprintf(stderr, "%s: --smooth full needs --transition mesh (its transition density is the mesh motion model's)\n", me);
        return ExitCode::UsageError;
    }
    config.recordForSmoothing = smoothFull;
    config.smoothingParticles = o.smoothingParticles;
    config.wifiSigmaDb = o.wifiSigma;
    config.wifiOutlierCap = o.wifiCap;
    config.wifiEffectiveAps = o.wifiEffectiveAps;
    config.wifiUnheardDbm = o.wifiUnheard;
    config.wifiLikelihoodExponent = o.wifiExponent;
    config.wifiReseedShare = o.wifiReseed;
    tool::applyDisable(o.disable, config);
    Localizer localizer(map, config);
    if (localizer.status() != Status::Ok) {
        std::fprintf(stderr, "%s: %s: %s\n", me, o.bundle.c_str(), localizer.detail().c_str());
        return ExitCode::InvalidInput;
    }
    if (!o.start.empty()) {
        if (o.start.size() != 3 || std::round(o.start[2]) != o.start[2]) {
            std::fprintf(stderr, "%s: --start must be X,Y,FLOOR (metres, metres, floor index), got %zu values\n", me, o.start.size());
            return ExitCode::UsageError;
        }
        if (localizer.startAt(o.start[0], o.start[1], static_cast<int>(o.start[2])) != Status::Ok) {
            std::fprintf(stderr, "%s: --start %g,%g,%g: %s\n", me, o.start[0], o.start[1], o.start[2], localizer.detail().c_str());
            return ExitCode::UsageError;
        }
    }

    std::vector<Row> rows;
    std::map<std::uint64_t, std::size_t> rowOfUpdate;
    std::size_t lostUpdates = 0, reseeds = 0, rides = 0;
    for (const SensorEvent& e : read.log.events) {
        if (!localizer.push(e)) continue;
        rowOfUpdate[localizer.updateCount()] = rows.size();
        rows.push_back({localizer.estimate(), localizer.lastReport()});
        lostUpdates += localizer.lastReport().lost;
        reseeds += localizer.lastReport().lost && localizer.lastReport().reseeded > 0;
        rides += localizer.lastReport().elevatorRides;
        if (o.smoothLag > 0)
            if (const auto s = localizer.smoothedEstimate()) rows[rowOfUpdate[s->update]].estimate = s->estimate;
    }
    if (o.smoothLag > 0)
        for (const auto& s : localizer.flushSmoothed()) rows[rowOfUpdate[s.update]].estimate = s.estimate;
    SmoothedTrack smoothed;
    if (smoothFull) {
        smoothed = localizer.smoothTrack();
        for (const SmoothedEstimate& s : smoothed.estimates) {
            const auto row = rowOfUpdate.find(s.update);
            if (row != rowOfUpdate.end()) rows[row->second].estimate = s.estimate;
        }
    }
    // The smoothed estimate knows nothing of the lost flag: keep the filter's.
    std::string error;
    if (!o.output.empty() && !saveAtomically(o.output, csvOf(rows), error)) {
        std::fprintf(stderr, "%s: %s\n", me, error.c_str());
        return ExitCode::OutputError;
    }

    // Ground truth in the plan frame with bundle floor indices.
    const LogFormat usedFormat = format ? *format : detectLogFormatOfFile(o.log).value_or(LogFormat::Native);
    const TruthFloorNumbering numbering = o.truthFloors == "auto"    ? truthFloorNumberingOf(usedFormat)
                                          : o.truthFloors == "named" ? TruthFloorNumbering::FloorName
                                                                     : TruthFloorNumbering::BundleIndex;
    const TruthPoints truthPoints = truthPointsOf(groundTruthOf(read.log), truthFloorIndices(bundle.metadata(), numbering), map.geo);
    const std::vector<TruthPoint>& truth = truthPoints.points;
    const std::size_t geoWithoutReference = truthPoints.withoutGeoreference;
    const std::size_t unmappedFloors = truthPoints.onUnknownFloors;
    std::vector<TrackPoint> track;
    for (const Row& r : rows) track.push_back({r.estimate.tMs, r.estimate.x, r.estimate.y, r.estimate.floor, r.report.lost, r.estimate.fixed});
    const TrackEvaluation ev = evaluateTrack(track, truth);

    if (!o.plot.empty()) {
        TrackPlotInput plot;
        plot.display = &bundle.display();
        for (const BundleFloor& f : bundle.metadata().floors) plot.floorNames.push_back(f.name.empty() ? f.id : f.name);
        plot.track = track;
        plot.truth = truth;
        plot.evaluation = truth.empty() ? nullptr : &ev;
        plot.title = "floor-localize replay " + std::filesystem::path(o.log).filename().string() + " on " + bundle.metadata().buildingId;
        if (!saveAtomically(o.plot, trackPlotSvg(plot), error)) {
            std::fprintf(stderr, "%s: %s\n", me, error.c_str());
            return ExitCode::OutputError;
        }
    }
    if (geoWithoutReference > 0)
        std::fprintf(stderr, "%s: warning: %zu ground-truth points are WGS-84 but the bundle has no georeference; not scored\n", me,
                     geoWithoutReference);
    if (unmappedFloors > 0)
        std::fprintf(stderr, "%s: warning: %zu ground-truth points name a floor the bundle does not have; scored without floor\n", me,
                     unmappedFloors);

    const double duration = rows.empty() ? 0.0 : static_cast<double>(rows.back().estimate.tMs - rows.front().estimate.tMs) / 1000.0;
    if (o.json) {
        std::printf("{\n  \"bundle\": %s,\n  \"log\": %s,\n  \"format\": %s,\n  \"events\": %zu,\n  \"particles\": %zu,\n"
                    "  \"seed\": %llu,\n  \"start\": %s,\n  \"updates\": %zu,\n  \"duration_s\": %s,\n  \"lost_updates\": %zu,\n"
                    "  \"reseeds\": %zu,\n  \"particle_elevator_moves\": %zu,\n  \"smoothing\": %s,\n",
                    jsonString(o.bundle).c_str(), jsonString(o.log).c_str(), jsonString(toString(usedFormat)).c_str(),
                    read.log.events.size(), config.particleCount, static_cast<unsigned long long>(o.seed),
                    o.start.empty() ? "\"unknown\"" : "\"given\"", rows.size(), formatNumber(duration, 1).c_str(), lostUpdates, reseeds, rides,
                    smoothingJson(o, smoothed).c_str());
        if (ev.points.empty()) {
            std::printf("  \"ground_truth\": null\n}\n");
        } else {
            std::printf("  \"ground_truth\": {\n    \"points\": %zu,\n    \"points_before_fix\": %zu,\n    \"median_m\": %s,\n"
                        "    \"p75_m\": %s,\n    \"p90_m\": %s,\n    \"mean_m\": %s,\n    \"max_m\": %s,\n    \"floor_hit_rate\": %s,\n"
                        "    \"lost_share\": %s\n  }\n}\n",
                        ev.points.size(), ev.pointsBeforeFix, formatNumber(ev.medianM, 3).c_str(), formatNumber(ev.p75M, 3).c_str(),
                        formatNumber(ev.p90M, 3).c_str(), formatNumber(ev.meanM, 3).c_str(), formatNumber(ev.maxM, 3).c_str(),
                        formatNumber(ev.floorHitRate, 4).c_str(), formatNumber(ev.lostShare, 4).c_str());
        }
        return ExitCode::Ok;
    }
    std::printf("bundle:              %s (%s, %zu floors)\n", o.bundle.c_str(), bundle.metadata().buildingId.c_str(),
                bundle.metadata().floors.size());
    std::printf("log:                 %s (%s, %zu events)\n", o.log.c_str(), std::string(toString(usedFormat)).c_str(),
                read.log.events.size());
    std::printf("particles:           %zu, seed %llu, start %s\n", config.particleCount, static_cast<unsigned long long>(o.seed),
                o.start.empty() ? "unknown (uniform over every floor)" : "given");
    std::printf("updates:             %zu over %s s (%zu flagged lost, %zu re-seeds, %zu particle elevator moves)\n", rows.size(),
                formatNumber(duration, 1).c_str(), lostUpdates, reseeds, rides);
    if (smoothFull)
        std::printf("smoothing:           full track, %zu particles per update; backward pass started again from the filter at %zu "
                    "updates\n",
                    config.smoothingParticles, smoothed.stats.restarts);
    else if (o.smoothLag > 0)
        std::printf("smoothing:           fixed lag of %zu updates\n", o.smoothLag);
    if (ev.points.empty()) {
        std::printf("ground truth:        none\n");
        return ExitCode::Ok;
    }
    if (ev.pointsBeforeFix > 0)
        std::printf("ground truth points: %zu (and %zu before the first fix, the first scan: not scored)\n", ev.points.size(),
                    ev.pointsBeforeFix);
    else
        std::printf("ground truth points: %zu\n", ev.points.size());
    std::printf("error:               median %s m, p75 %s m, p90 %s m, mean %s m, max %s m\n", formatNumber(ev.medianM, 2).c_str(),
                formatNumber(ev.p75M, 2).c_str(), formatNumber(ev.p90M, 2).c_str(), formatNumber(ev.meanM, 2).c_str(),
                formatNumber(ev.maxM, 2).c_str());
    std::printf("floor:               %s %% right\n", formatNumber(100.0 * ev.floorHitRate, 1).c_str());
    std::printf("lost:                %s %% of the time\n", formatNumber(100.0 * ev.lostShare, 1).c_str());
    return ExitCode::Ok;
}

}  // namespace

void addReplayCommand(CLI::App& app) {
    auto options = std::make_shared<ReplayOptions>();
    CLI::App* cmd = app.add_subcommand("replay", "The particle filter on a map bundle over a recorded log, scored against its ground truth");
    cmd->add_option("--bundle", options->bundle, "Map bundle (.floorbundle)")->required()->check(CLI::ExistingFile);
    cmd->add_option("--log", options->log, "Sensor log file")->required()->check(CLI::ExistingFile);
    cmd->add_option("--format", options->format, "Log format: auto, native, ilc or ipin")
        ->check(CLI::IsMember({"auto", "native", "ilc", "ipin"}));
    cmd->add_option("--start", options->start, "Known start X,Y,FLOOR (metres, floor index); default: unknown")
        ->delimiter(',')
        ->expected(3);
    cmd->add_option("--seed", options->seed, "Random seed (same seed, same track)");
    cmd->add_option("--particles", options->particles, "Number of particles")->check(CLI::Range(1, 1000000));
    cmd->add_option("--threads", options->threads, "Worker threads (0: one per core)")->check(CLI::Range(0, 64));
    cmd->add_option("--estimator", options->estimator, "Estimate: cluster (densest place) or mean (weighted average)")
        ->check(CLI::IsMember({"cluster", "mean"}));
    cmd->add_option("--transition", options->transition, "Movement model: mesh or grid (random walks, Algorithm 1)")
        ->check(CLI::IsMember({"mesh", "grid"}));
    cmd->add_option("--smooth-lag", options->smoothLag, "Fixed-lag smoothing over N updates (0: off)")->check(CLI::Range(0, 100));
    cmd->add_option("--smooth", options->smooth, "full: smooth the whole track off-line after the log (forward filtering, backward smoothing); off")
        ->check(CLI::IsMember({"off", "full"}));
    cmd->add_option("--smoothing-particles", options->smoothingParticles, "Particles kept per update for --smooth full")
        ->check(CLI::Range(1, 100000));
    cmd->add_option("--truth-floors", options->truthFloors,
                    "How the log's ground-truth floors are numbered: index (bundle floor index), named (F1 = 0, B1 = -1), auto")
        ->check(CLI::IsMember({"auto", "index", "named"}));
    cmd->add_option("--wifi-sigma", options->wifiSigma, "σ of the Wi-Fi likelihood per access point, dB (thesis: 10)")
        ->check(CLI::Range(1.0, 50.0));
    cmd->add_option("--wifi-cap", options->wifiCap, "Cap of each access point's r²/(2σ²) in the Wi-Fi likelihood (0: none)")
        ->check(CLI::Range(0.0, 1000.0));
    cmd->add_option("--wifi-effective-aps", options->wifiEffectiveAps,
                    "A scan counts as at most this many independent access points (0: all)")
        ->check(CLI::Range(0.0, 1000.0));
    cmd->add_option("--wifi-unheard", options->wifiUnheard,
                    "An access point predicted above this many dBm but not heard counts as heard at it (-200: off)")
        ->capture_default_str()
        ->check(CLI::Range(-200.0, 0.0));
    cmd->add_option("--wifi-exponent", options->wifiExponent,
                    "While tracking, each scan's Wi-Fi likelihood is raised to this power (1: every scan fully)")
        ->check(CLI::Range(0.05, 1.0))
        ->capture_default_str();
    cmd->add_option("--wifi-reseed", options->wifiReseed, "Share of particles drawn from every Wi-Fi scan's likelihood (0: off)")
        ->check(CLI::Range(0.0, 0.5));
    cmd->add_option("--disable", options->disable, tool::kDisableHelp)->delimiter(',')->check(CLI::IsMember(tool::disableChoices()));
    cmd->add_option("-o,--output", options->output, "Track CSV (t_ms,x,y,z,floor,...), one row per update");
    cmd->add_option("--plot", options->plot, "SVG of the estimated and true paths on the plan and the error over time");
    cmd->add_flag("--json", options->json, "Print JSON instead of text");
    cmd->callback([options]() {
        const libfloor::rt::tool::ExitCode rc = runReplayCommand(*options);
        if (rc != libfloor::rt::tool::ExitCode::Ok) throw CLI::RuntimeError(libfloor::rt::tool::toInt(rc));
    });
}
