// SPDX-License-Identifier: Apache-2.0
#include "evaluate_report.hpp"

#include "tool_output.hpp"

#include <libfloor_rt/number_format.hpp>

#include <libfloor_rt/sensors/angles.hpp>

#include <algorithm>
#include <cstdarg>
#include <cstdio>

namespace libfloor::rt::tool {

namespace {

std::string format(const char* fmt, ...) {
    char buf[1024];
    va_list args;
    va_start(args, fmt);
    std::vsnprintf(buf, sizeof buf, fmt, args);
    va_end(args);
    return buf;
}

std::vector<WalkScore> scoresOf(const Evaluation& e, const WalkScore* (*pick)(const WalkResult&)) {
    std::vector<WalkScore> scores;
    for (const WalkResult& w : e.walks)
        if (w.hasTruth())
            if (const WalkScore* s = pick(w)) scores.push_back(*s);
    return scores;
}

std::vector<PdrEvaluation> pdrOf(const Evaluation& e) {
    std::vector<PdrEvaluation> walks;
    for (const WalkResult& w : e.walks)
        if (w.hasTruth()) walks.push_back(w.pdr);
    return walks;
}

std::string smoothingLabel(const SmoothingRequest& s) {
    if (s.mode == SmoothingMode::FixedLag) return "fixed-lag (lag " + std::to_string(s.lag) + " updates)";
    return std::string(toString(s.mode));
}

double seconds(std::int64_t ms) { return static_cast<double>(ms) / 1000.0; }

// ---- text

std::string firstFixCell(const WalkScore& s) {
    return s.timeToFirstFixMs ? formatNumber(seconds(*s.timeToFirstFixMs), 1) : formatNumber(seconds(s.durationMs), 1) + "*";
}

std::string walkRow(const std::string& name, std::size_t nameWidth, const char* track, const WalkResult& w, const WalkScore& s) {
    const TrackEvaluation& ev = s.evaluation;
    if (!s.scored())
        return format("%-*s  %-9s %7.1f %6d  no truth point at or after the first estimate\n", static_cast<int>(nameWidth), name.c_str(),
                      track, seconds(w.durationMs), 0);
    return format("%-*s  %-9s %7.1f %6zu %7.2f %7.2f %7.2f %7.2f %7.1f %8s %6.1f\n", static_cast<int>(nameWidth), name.c_str(), track,
                  seconds(w.durationMs), ev.points.size(), ev.medianM, ev.p75M, ev.p90M, ev.meanM, 100.0 * ev.floorHitRate,
                  firstFixCell(s).c_str(), 100.0 * s.lostTimeShare());
}

std::string pooledRow(const char* label, const PooledScore& p, bool withLost) {
    const ErrorFigures& f = p.errors;
    return format("%-28s %6zu %7.2f %7.2f %7.2f %7.2f %7.1f %7.2f %8.1f %5zu %7s\n", label, f.points, f.medianM, f.p75M, f.p90M, f.meanM,
                  100.0 * f.floorHitRate, f.ipinScoreM, p.medianTimeToFirstFixS, p.walksWithoutFix,
                  withLost ? formatNumber(100.0 * p.lostTimeShare, 1).c_str() : "-");
}

// ---- JSON

std::string jsonNumber(double v, int decimals = 3) { return formatNumber(v, decimals); }

std::string walkScoreJson(const WalkScore& s, const std::string& indent) {
    const TrackEvaluation& ev = s.evaluation;
    std::string j = "{\n";
    j += indent + "  \"points\": " + std::to_string(ev.points.size()) + ",\n";
    j += indent + "  \"points_before_fix\": " + std::to_string(ev.pointsBeforeFix) + ",\n";
    j += indent + "  \"median_m\": " + jsonNumber(ev.medianM) + ",\n";
    j += indent + "  \"p75_m\": " + jsonNumber(ev.p75M) + ",\n";
    j += indent + "  \"p90_m\": " + jsonNumber(ev.p90M) + ",\n";
    j += indent + "  \"mean_m\": " + jsonNumber(ev.meanM) + ",\n";
    j += indent + "  \"max_m\": " + jsonNumber(ev.maxM) + ",\n";
    j += indent + "  \"floor_hit_rate\": " + jsonNumber(ev.floorHitRate, 4) + ",\n";
    j += indent + "  \"ipin_score_m\": " + jsonNumber(ev.ipinScoreM) + ",\n";
    j += indent + "  \"first_fix_s\": " + (s.timeToFirstFixMs ? jsonNumber(seconds(*s.timeToFirstFixMs), 3) : "null") + ",\n";
    j += indent + "  \"first_fix_or_duration_s\": " + jsonNumber(seconds(s.firstFixOrDurationMs())) + ",\n";
    j += indent + "  \"lost_time_share\": " + jsonNumber(s.lostTimeShare(), 4) + "\n";
    return j + indent + "}";
}

std::string pooledJson(const PooledScore& p, const std::string& indent) {
    const ErrorFigures& f = p.errors;
    std::string j = "{\n";
    j += indent + "  \"walks\": " + std::to_string(p.walks) + ",\n";
    j += indent + "  \"points\": " + std::to_string(f.points) + ",\n";
    j += indent + "  \"points_before_fix\": " + std::to_string(p.pointsBeforeFix) + ",\n";
    j += indent + "  \"median_m\": " + jsonNumber(f.medianM) + ",\n";
    j += indent + "  \"p75_m\": " + jsonNumber(f.p75M) + ",\n";
    j += indent + "  \"p90_m\": " + jsonNumber(f.p90M) + ",\n";
    j += indent + "  \"mean_m\": " + jsonNumber(f.meanM) + ",\n";
    j += indent + "  \"max_m\": " + jsonNumber(f.maxM) + ",\n";
    j += indent + "  \"floor_hit_rate\": " + jsonNumber(f.floorHitRate, 4) + ",\n";
    j += indent + "  \"ipin_score_m\": " + jsonNumber(f.ipinScoreM) + ",\n";
    j += indent + "  \"median_first_fix_s\": " + jsonNumber(p.medianTimeToFirstFixS) + ",\n";
    j += indent + "  \"walks_without_fix\": " + std::to_string(p.walksWithoutFix) + ",\n";
    j += indent + "  \"lost_time_share\": " + jsonNumber(p.lostTimeShare, 4) + "\n";
    return j + indent + "}";
}

std::string pdrJson(const PdrTrack& track, const PdrEvaluation& ev, const std::string& indent) {
    if (!ev.valid) return "null";
    std::string j = "{\n";
    j += indent + "  \"steps\": " + std::to_string(track.stepCount) + ",\n";
    j += indent + "  \"truth_path_length_m\": " + jsonNumber(ev.truthPathLengthM) + ",\n";
    j += indent + "  \"pdr_path_length_m\": " + jsonNumber(ev.pdrPathLengthM) + ",\n";
    j += indent + "  \"path_length_error_percent\": " + jsonNumber(ev.pathLengthErrorPercent, 2) + ",\n";
    j += indent + "  \"final_position_error_m\": " + jsonNumber(ev.finalPositionErrorM) + ",\n";
    j += indent + "  \"mean_position_error_m\": " + jsonNumber(ev.meanPositionErrorM) + ",\n";
    j += indent + "  \"final_error_per_100m\": " + jsonNumber(perHundredMetres(ev.finalPositionErrorM, ev.truthPathLengthM)) + ",\n";
    j += indent + "  \"mean_error_per_100m\": " + jsonNumber(perHundredMetres(ev.meanPositionErrorM, ev.truthPathLengthM)) + ",\n";
    j += indent + "  \"median_abs_heading_error_deg\": " + jsonNumber(ev.medianAbsHeadingErrorRad * kRadToDeg, 2) + "\n";
    return j + indent + "}";
}

std::string pooledPdrJson(const PooledPdrEvaluation& p, const std::string& indent) {
    std::string j = "{\n";
    j += indent + "  \"walks\": " + std::to_string(p.walks) + ",\n";
    j += indent + "  \"median_final_error_per_100m\": " + jsonNumber(p.finalErrorPer100M) + ",\n";
    j += indent + "  \"median_mean_error_per_100m\": " + jsonNumber(p.meanErrorPer100M) + ",\n";
    j += indent + "  \"median_path_length_error_percent\": " + jsonNumber(p.pathLengthErrorPercent, 2) + ",\n";
    j += indent + "  \"median_abs_heading_error_deg\": " + jsonNumber(p.medianAbsHeadingErrorRad * kRadToDeg, 2) + "\n";
    return j + indent + "}";
}

}  // namespace

PooledScore pooledRealTime(const Evaluation& e) {
    const auto scores = scoresOf(e, [](const WalkResult& w) -> const WalkScore* { return &w.realTime.score; });
    return poolWalkScores(scores);
}

std::optional<PooledScore> pooledSmoothed(const Evaluation& e) {
    if (e.settings.smoothing.mode == SmoothingMode::None) return std::nullopt;
    const auto scores = scoresOf(e, [](const WalkResult& w) -> const WalkScore* { return w.smoothed ? &w.smoothed->score : nullptr; });
    return poolWalkScores(scores);
}

PooledScore pooledWifiAlone(const Evaluation& e) {
    const auto scores = scoresOf(e, [](const WalkResult& w) -> const WalkScore* { return &w.wifiAlone; });
    return poolWalkScores(scores);
}

std::string evaluationText(const Evaluation& e) {
    const EvaluationSettings& s = e.settings;
    std::size_t withTruth = 0;
    std::size_t nameWidth = 4;
    for (const WalkResult& w : e.walks) {
        withTruth += w.hasTruth();
        nameWidth = std::max(nameWidth, w.name.size());
    }
    std::string out;
    out += format("bundle:      %s (%s, %zu floors)\n", s.bundlePath.c_str(), s.buildingId.c_str(), s.floors);
    out += format("walks:       %zu (%zu with ground truth, %zu without)\n", e.walks.size(), withTruth, e.walks.size() - withTruth);
    out += format("filter:      %zu particles, seed %llu, start %s, smoothing %s\n", s.particles, static_cast<unsigned long long>(s.seed),
                  s.startAtTruth ? "at the first ground-truth point (heading unknown)" : "unknown (uniform over every floor)",
                  smoothingLabel(s.smoothing).c_str());

    out += "\nper walk (rt: real time, sm: smoothed; errors in m, first fix in s, * = never within 5 m on the right floor)\n";
    out += format("%-*s  %-9s %7s %6s %7s %7s %7s %7s %7s %8s %6s\n", static_cast<int>(nameWidth), "walk", "track", "dur s", "points",
                  "median", "p75", "p90", "mean", "floor%", "1st fix", "lost%");
    for (const WalkResult& w : e.walks) {
        if (!w.hasTruth()) {
            out += format("%-*s  no truth (%.1f s, %zu events): not scored\n", static_cast<int>(nameWidth), w.name.c_str(),
                          seconds(w.durationMs), w.events);
            continue;
        }
        out += walkRow(w.name, nameWidth, "rt", w, w.realTime.score);
        if (w.smoothed) out += walkRow("", nameWidth, "sm", w, w.smoothed->score);
    }
    const PooledScore realTime = pooledRealTime(e);
    if (realTime.walks == 0) {
        out += "\nno walk has a scored truth point: nothing to pool\n";
        return out;
    }

    const std::optional<PooledScore> smoothed = pooledSmoothed(e);
    const PooledScore wifi = pooledWifiAlone(e);
    const char* header = "%-28s %6s %7s %7s %7s %7s %7s %7s %8s %5s %7s\n";
    out += format("\npooled over the %zu walks with scored truth points (every such point; first fix: median over the walks)\n",
                  realTime.walks);
    out += format(header, "track", "points", "median", "p75", "p90", "mean", "floor%", "IPIN", "1st fix", "never", "lost%");
    out += pooledRow("real time", realTime, true);
    if (smoothed) out += pooledRow("smoothed", *smoothed, true);
    if (realTime.pointsBeforeFix > 0)
        out += format("(%zu truth points came before their walk's first fix (its first scan) and are not scored)\n",
                      realTime.pointsBeforeFix);

    std::size_t scans = 0, fixes = 0;
    for (const WalkResult& w : e.walks) {
        scans += w.hasTruth() ? w.wifiScans : 0;
        fixes += w.hasTruth() ? w.wifiFixes : 0;
    }
    out += format("\nerror budget (pooled as above; Wi-Fi alone: the best radio-map vertex of each scan, %zu of %zu scans usable)\n", fixes,
                  scans);
    out += format(header, "source", "points", "median", "p75", "p90", "mean", "floor%", "IPIN", "1st fix", "never", "lost%");
    out += pooledRow("Wi-Fi alone", wifi, false);
    out += pooledRow("filter, real time", realTime, true);
    if (smoothed) out += pooledRow("filter, smoothed", *smoothed, true);
    const PooledPdrEvaluation pdr = poolPdrEvaluations(pdrOf(e));
    out += format("dead reckoning alone from the true start (fixed 70 cm step, aligned on the first truth segment; medians over %zu walks):\n",
                  pdr.walks);
    out += format("  drift %.2f m per 100 m walked (final error), %.2f m per 100 m (mean error); path length error %+.1f %%; "
                  "heading error %.1f deg\n",
                  pdr.finalErrorPer100M, pdr.meanErrorPer100M, pdr.pathLengthErrorPercent, pdr.medianAbsHeadingErrorRad * kRadToDeg);
    return out;
}

std::string evaluationJson(const Evaluation& e) {
    const EvaluationSettings& s = e.settings;
    std::string j = "{\n";
    j += "  \"bundle\": " + jsonString(s.bundlePath) + ",\n";
    j += "  \"building\": " + jsonString(s.buildingId) + ",\n";
    j += "  \"floors\": " + std::to_string(s.floors) + ",\n";
    j += "  \"options\": {\n";
    j += "    \"format\": " + jsonString(s.format) + ",\n";
    j += "    \"particles\": " + std::to_string(s.particles) + ",\n";
    j += "    \"seed\": " + std::to_string(s.seed) + ",\n";
    j += std::string("    \"start\": ") + (s.startAtTruth ? "\"true\"" : "\"unknown\"") + ",\n";
    j += "    \"smooth\": " + jsonString(toString(s.smoothing.mode)) + ",\n";
    j += "    \"lag\": " + (s.smoothing.mode == SmoothingMode::FixedLag ? std::to_string(s.smoothing.lag) : std::string("null")) + ",\n";
    j += "    \"first_fix_radius_m\": " + jsonNumber(kFirstFixRadiusM, 1) + ",\n";
    j += "    \"ipin_floor_penalty_m\": " + jsonNumber(kIpinFloorPenaltyM, 1) + "\n";
    j += "  },\n";
    j += "  \"walks\": [";
    for (std::size_t i = 0; i < e.walks.size(); ++i) {
        const WalkResult& w = e.walks[i];
        j += i == 0 ? "\n" : ",\n";
        j += "    {\n";
        j += "      \"log\": " + jsonString(w.path) + ",\n";
        j += "      \"name\": " + jsonString(w.name) + ",\n";
        j += "      \"format\": " + jsonString(toString(w.format)) + ",\n";
        j += "      \"events\": " + std::to_string(w.events) + ",\n";
        j += "      \"skipped_lines\": " + std::to_string(w.skippedLines) + ",\n";
        j += "      \"duration_s\": " + jsonNumber(seconds(w.durationMs)) + ",\n";
        j += "      \"truth_points\": " + std::to_string(w.truth.size()) + ",\n";
        if (!w.hasTruth()) {
            j += "      \"status\": \"no truth\"\n    }";
            continue;
        }
        j += "      \"status\": \"ok\",\n";
        j += "      \"updates\": " + std::to_string(w.realTime.replay.track.size()) + ",\n";
        j += "      \"lost_updates\": " + std::to_string(w.realTime.replay.lostUpdates) + ",\n";
        j += "      \"reseeds\": " + std::to_string(w.realTime.replay.reseeds) + ",\n";
        j += "      \"real_time\": " + walkScoreJson(w.realTime.score, "      ") + ",\n";
        j += "      \"smoothed\": " + (w.smoothed ? walkScoreJson(w.smoothed->score, "      ") : std::string("null")) + ",\n";
        j += "      \"wifi_scans\": " + std::to_string(w.wifiScans) + ",\n";
        j += "      \"wifi_fixes\": " + std::to_string(w.wifiFixes) + ",\n";
        j += "      \"wifi_alone\": " + walkScoreJson(w.wifiAlone, "      ") + ",\n";
        j += "      \"dead_reckoning\": " + pdrJson(w.pdrTrack, w.pdr, "      ") + "\n";
        j += "    }";
    }
    j += e.walks.empty() ? "],\n" : "\n  ],\n";
    const PooledScore realTime = pooledRealTime(e);
    if (realTime.walks == 0) return j + "  \"pooled\": null\n}\n";
    const std::optional<PooledScore> smoothed = pooledSmoothed(e);
    j += "  \"pooled\": {\n";
    j += "    \"real_time\": " + pooledJson(realTime, "    ") + ",\n";
    j += "    \"smoothed\": " + (smoothed ? pooledJson(*smoothed, "    ") : std::string("null")) + ",\n";
    j += "    \"wifi_alone\": " + pooledJson(pooledWifiAlone(e), "    ") + ",\n";
    j += "    \"dead_reckoning\": " + pooledPdrJson(poolPdrEvaluations(pdrOf(e)), "    ") + "\n";
    j += "  }\n}\n";
    return j;
}

}  // namespace libfloor::rt::tool
