// SPDX-License-Identifier: Apache-2.0
// floor-localize pdr: pedestrian dead reckoning alone on a recorded log, scored against the
// log's ground truth when it has some.

#include <libfloor_rt/evaluation/pdr_evaluation.hpp>
#include <libfloor_rt/logs/sensor_log_file.hpp>
#include <libfloor_rt/number_format.hpp>
#include <libfloor_rt/sensors/angles.hpp>
#include <libfloor_rt/sensors/dead_reckoning.hpp>

#include "exit_code.hpp"
#include "tool_output.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <memory>
#include <string>

namespace {

using libfloor::rt::tool::ExitCode;

using libfloor::rt::tool::jsonString;
using libfloor::rt::tool::saveAtomically;

using namespace libfloor::rt;

struct PdrOptions {
    std::string log;
    std::string format = "auto";
    std::string stepLength = "fixed";
    bool json = false;
};

void printSkips(const LogReadStats& stats, bool json) {
    if (json) {
        std::printf("  \"skipped_lines\": %zu,\n  \"skipped_by_reason\": {", stats.skippedLines);
        bool first = true;
        for (const auto& [reason, n] : stats.skippedByReason) {
            std::printf("%s%s: %zu", first ? "" : ", ", jsonString(toString(reason)).c_str(), n);
            first = false;
        }
        std::printf("},\n");
        return;
    }
    std::printf("skipped lines:       %zu", stats.skippedLines);
    for (const auto& [reason, n] : stats.skippedByReason) std::printf("  %s=%zu", std::string(toString(reason)).c_str(), n);
    std::printf("\n");
}

ExitCode runPdrCommand(const PdrOptions& options) {
    std::optional<LogFormat> format;
    if (options.format != "auto") format = logFormatFromName(options.format);
    const LogReadResult read = readSensorLogFile(options.log, format);
    if (!read.ok()) {
        std::fprintf(stderr, "floor-localize pdr: %s\n", read.error.c_str());
        return ExitCode::InvalidInput;
    }
    PdrConfig config;
    if (options.stepLength == "dynamic") config.stepLength = dynamicStepLengthDefaults();
    const PdrTrack track = runPdr(read.log, config);
    const PdrEvaluation ev = evaluatePdr(track, groundTruthOf(read.log));

    if (options.json) {
        std::printf("{\n  \"log\": %s,\n  \"events\": %zu,\n", jsonString(options.log).c_str(), read.log.events.size());
        printSkips(read.stats, true);
        std::printf("  \"step_length_model\": %s,\n  \"steps\": %zu,\n  \"weak_step_candidates\": %zu,\n"
                    "  \"path_length_m\": %.3f,\n  \"final_heading_deg\": %.2f,\n",
                    jsonString(options.stepLength).c_str(), track.stepCount, track.weakStepCandidates, track.pathLengthM,
                    track.points.empty() ? 0.0 : track.points.back().headingRad * kRadToDeg);
        if (ev.valid) {
            std::printf("  \"ground_truth\": {\n    \"points\": %zu,\n    \"steps_in_window\": %zu,\n"
                        "    \"truth_path_length_m\": %.3f,\n    \"pdr_path_length_m\": %.3f,\n"
                        "    \"path_length_error_percent\": %.2f,\n    \"alignment_rotation_deg\": %.2f,\n"
                        "    \"final_position_error_m\": %.3f,\n    \"mean_position_error_m\": %.3f,\n"
                        "    \"max_position_error_m\": %.3f,\n    \"heading_segments\": %zu,\n"
                        "    \"median_abs_heading_error_deg\": %.2f,\n    \"mean_abs_heading_error_deg\": %.2f\n  }\n}\n",
                        ev.truthPoints, ev.stepsInWindow, ev.truthPathLengthM, ev.pdrPathLengthM, ev.pathLengthErrorPercent,
                        ev.alignmentRotationRad * kRadToDeg, ev.finalPositionErrorM, ev.meanPositionErrorM,
                        ev.maxPositionErrorM, ev.headingSegments, ev.medianAbsHeadingErrorRad * kRadToDeg,
                        ev.meanAbsHeadingErrorRad * kRadToDeg);
        } else {
            std::printf("  \"ground_truth\": null\n}\n");
        }
        return ExitCode::Ok;
    }
    std::printf("log:                 %s\n", options.log.c_str());
    std::printf("events:              %zu\n", read.log.events.size());
    printSkips(read.stats, false);
    std::printf("step length model:   %s\n", options.stepLength.c_str());
    std::printf("steps:               %zu (%zu weak candidates ignored)\n", track.stepCount, track.weakStepCandidates);
    std::printf("path length:         %s m\n", formatNumber(track.pathLengthM, 2).c_str());
    if (!ev.valid) {
        std::printf("ground truth:        none\n");
        return ExitCode::Ok;
    }
    std::printf("ground truth points: %zu\n", ev.truthPoints);
    std::printf("truth path length:   %s m (polyline through the ground-truth points)\n", formatNumber(ev.truthPathLengthM, 2).c_str());
    const std::string lengthError = formatNumber(ev.pathLengthErrorPercent, 2);
    std::printf("PDR path length:     %s m over the same time (%zu steps), error %s%s %%\n", formatNumber(ev.pdrPathLengthM, 2).c_str(),
                ev.stepsInWindow, lengthError.front() == '-' ? "" : "+", lengthError.c_str());
    std::printf("start alignment:     rotated by %s deg onto the first ground-truth segment\n",
                formatNumber(ev.alignmentRotationRad * kRadToDeg, 2).c_str());
    std::printf("position error:      final %s m, mean %s m, max %s m\n", formatNumber(ev.finalPositionErrorM, 2).c_str(),
                formatNumber(ev.meanPositionErrorM, 2).c_str(), formatNumber(ev.maxPositionErrorM, 2).c_str());
    std::printf("heading error:       median %s deg, mean %s deg over %zu segments\n",
                formatNumber(ev.medianAbsHeadingErrorRad * kRadToDeg, 2).c_str(), formatNumber(ev.meanAbsHeadingErrorRad * kRadToDeg, 2).c_str(),
                ev.headingSegments);
    return ExitCode::Ok;
}

}  // namespace

void addPdrCommand(CLI::App& app) {
    auto options = std::make_shared<PdrOptions>();
    CLI::App* cmd = app.add_subcommand("pdr", "Dead reckoning alone (steps + gyroscope heading) on a recorded log");
    cmd->add_option("--log", options->log, "Sensor log file")->required()->check(CLI::ExistingFile);
    cmd->add_option("--format", options->format, "Log format: auto, native, ilc or ipin")
        ->check(CLI::IsMember({"auto", "native", "ilc", "ipin"}));
    cmd->add_option("--step-length", options->stepLength, "Step length model: fixed (70 cm) or dynamic")
        ->check(CLI::IsMember({"fixed", "dynamic"}));
    cmd->add_flag("--json", options->json, "Print JSON instead of text");
    cmd->callback([options]() {
        const libfloor::rt::tool::ExitCode rc = runPdrCommand(*options);
        if (rc != libfloor::rt::tool::ExitCode::Ok) throw CLI::RuntimeError(libfloor::rt::tool::toInt(rc));
    });
}
