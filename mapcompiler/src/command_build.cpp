// SPDX-License-Identifier: GPL-3.0-or-later
// `mapcompiler build FILE -o OUT.floorbundle [options] [--json]`: the whole pipeline from a
// floorplan to the map bundle the phone loads (libfloor/bundle/map_build.hpp). Progress goes to
// stderr (one updating line on a terminal, plain lines otherwise), the summary to stdout: chunk
// sizes, counts and the time per stage (left out with --no-timings, so that logs and golden
// cases compare byte for byte). Any error names the element and stops before a file is written.
#include "building_files.hpp"
#include "command_error.hpp"
#include "commands.hpp"
#include "output.hpp"
#include "resource_limits.hpp"

#include <libfloor/bundle/map_build.hpp>
#include <libfloor/io/atomic_file.hpp>
#include <libfloor/io/number_format.hpp>
#include <libfloor/wifi/model_kind.hpp>

#include <CLI/CLI.hpp>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <new>
#include <string_view>

#if defined(__unix__) || defined(__APPLE__)
#include <unistd.h>
#endif

namespace libfloor::cli {

namespace {

bool isTerminal(const std::ostream& stream) {
#if defined(__unix__) || defined(__APPLE__)
    return &stream == &std::cerr && ::isatty(STDERR_FILENO) == 1;
#else
    (void)stream;
    return false;
#endif
}

std::string seconds(double value) { return libfloor::formatNumber(value, 3); }

class BuildCommand : public Command {
public:
    CLI::App* declare(CLI::App& parent) override {
        CLI::App* app = parent.add_subcommand("build", "Compile a floorplan into a map bundle (*.floorbundle) for the runtime");
        app->add_option("file", m_file, "The *.floorplan.json to compile")->required();
        app->add_option("-o,--output", m_output, "The bundle to write")->required();
        app->add_option("--grid-spacing", m_options.gridSpacing, "Navigation grid spacing gs, metres (whole centimetres)")
            ->capture_default_str();
        app->add_option("--clearance", m_options.clearance, "Distance kept from walls, metres")->capture_default_str();
        app->add_option("--max-edge", m_options.maxEdgeLength, "Longest navigation-mesh edge, metres")->capture_default_str();
        app->add_option("--wifi-model", m_options.wifiModel, "Signal model kind to predict with (ld, ldc, ldcw, ...)")
            ->capture_default_str();
        app->add_option("--prediction-threshold", m_options.predictionThreshold,
                        "Weaker predictions (dBm) are not stored")
            ->capture_default_str();
        app->add_option("--prediction-budget", m_budgetMib,
                        "MiB each prediction chunk may take; beyond it every point keeps only its strongest access "
                        "points (0: no budget)")
            ->capture_default_str();
        app->add_flag("--grid", m_grid, "Also store the navigation grid and its predictions (for the grid filter)");
        app->add_flag("--no-grid", m_noGrid, "Leave out the navigation grid and its predictions (the default)");
        app->add_flag("--no-empiric-fallback", m_noEmpiricFallback,
                      "Leave access points without the model unpredicted, even at known positions (default: the empiric "
                      "model eld-empiric)");
        app->add_option("--survey-correction", m_surveyCorrection,
                        "Krig the models' residuals at the references and walks into the predictions and store their "
                        "sigma per point (on when the building has any)")
            ->check(CLI::IsMember({"on", "off"}))
            ->capture_default_str();
        app->add_flag("--with-glb", m_options.embedGlb, "Embed the 3D building as binary glTF");
        app->add_flag("--no-timings", m_noTimings, "Leave the per-stage times out of the summary");
        app->add_flag("--json", m_json, "Print the summary as one JSON object");
        addResourceLimitOptions(*app, m_limits);
        return app;
    }

    void setup() override {
        if (m_grid && m_noGrid) throw UsageError("build: --grid and --no-grid exclude each other");
        m_options.includeGrid = m_grid;
        if (!(m_budgetMib >= 0.0 && m_budgetMib <= 4096.0)) throw UsageError("build: --prediction-budget must be between 0 and 4096 MiB");
        m_options.predictionBudgetBytes = static_cast<std::size_t>(std::llround(m_budgetMib * 1048576.0));
        m_options.empiricFallback = !m_noEmpiricFallback;
        m_options.surveyCorrection = m_surveyCorrection == "on";
        if (!wifiModelKindFromString(m_options.wifiModel)) {
            std::string names;
            for (WifiModelKind kind : allWifiModelKinds()) names += (names.empty() ? "" : ", ") + std::string(toString(kind));
            throw UsageError("build: unknown --wifi-model '" + m_options.wifiModel + "'; known: " + names);
        }
        if (!(m_options.clearance >= 0.0 && m_options.clearance <= 2.0)) throw UsageError("build: --clearance must be between 0 and 2 m");
        if (!(m_options.maxEdgeLength >= 0.1 && m_options.maxEdgeLength <= 100.0))
            throw UsageError("build: --max-edge must be between 0.1 and 100 m");
        const double cm = m_options.gridSpacing * 100.0;
        if (!(cm >= 1.0 && cm <= 500.0 && std::abs(cm - std::round(cm)) < 1e-6))
            throw UsageError("build: --grid-spacing must be a whole number of centimetres between 0.01 and 5 m");
        if (m_options.predictionThreshold < -128 || m_options.predictionThreshold > 0)
            throw UsageError("build: --prediction-threshold must be between -128 and 0 dBm");
        checkResourceLimits(m_limits, "build");
    }

    ExitCode run(Streams& streams) override {
        return runWithinLimits(m_limits, "build", "no bundle written", streams.err,
                               [&](ResourceGuard& guard) { return runGuarded(streams, guard); });
    }

private:
    ExitCode runGuarded(Streams& streams, ResourceGuard& guard) {
        guard.enterStage("read");
        const Building building = loadBuildingOrFail(m_file, streams.err);
        const bool terminal = isTerminal(streams.err);
        int shownPercent = -1;
        auto progress = [&](const MapBuildProgress& p) {
            const auto held = guard.holdOutput();
            const std::string step = "[" + std::to_string(p.index + 1) + "/" + std::to_string(p.count) + "] " + std::string(p.stage);
            if (p.intermediate) {
                // A terminal shows how far the stage is; logs get the stage starts only.
                const int percent = static_cast<int>(p.fraction * 100.0);
                if (terminal && percent != shownPercent)
                    streams.err << "\r\033[K" << step << " " << percent << " %" << std::flush;
                shownPercent = percent;
                return;
            }
            shownPercent = -1;
            if (!p.done) guard.enterStage(step);
            if (terminal) {
                streams.err << "\r\033[K" << step << (p.done ? " " + seconds(p.seconds) + " s" : " ...") << std::flush;
                if (p.done && p.index + 1 == p.count) streams.err << '\n';
            } else if (!p.done) {
                streams.err << "build: " << step << '\n';
            }
        };
        const MapBuildResult result = buildMapBundle(building, m_options, progress);
        auto held = guard.holdOutput();
        if (terminal && !result.ok) streams.err << '\n';
        printDiagnostics(streams.err, result.diagnostics, m_file);
        if (!result.ok) {
            if (hasErrorWithCode(result.diagnostics, "build-out-of-memory")) guard.reportOutOfMemory();
            const ExitCode code = exitCodeFor(result.diagnostics);
            throw CommandFailure(code == ExitCode::Ok ? ExitCode::InvalidInput : code, "build: no bundle written");
        }
        // The bundle is complete: it is written whatever the clock says.
        guard.disarm(held);
        guard.enterStage("write");
        std::string error;
        const std::string_view bytes(reinterpret_cast<const char*>(result.bundle.data()), result.bundle.size());
        if (!writeFileAtomically(m_output, bytes, &error)) throw CommandFailure(ExitCode::IoError, "build: " + error);
        if (m_json) printJsonSummary(streams.out, building, result);
        else printTextSummary(streams.out, building, result);
        return ExitCode::Ok;
    }

    void printTextSummary(std::ostream& out, const Building& building, const MapBuildResult& result) const {
        const MapBuildCounts& c = result.counts;
        out << "wrote " << m_output << " (" << result.bundle.size() << " bytes)\n";
        out << "building: " << building.id << ", " << c.floors << (c.floors == 1 ? " floor\n" : " floors\n");
        out << "chunks:\n";
        for (const MapBuildChunkSize& chunk : result.chunks) out << "  " << chunk.id << "  " << chunk.bytes << " bytes\n";
        out << "navigation mesh: " << c.meshVertices << " vertices, " << c.meshTriangles << " triangles, " << c.elevatorStops
            << " elevator stops\n";
        if (m_options.includeGrid) out << "navigation grid: " << c.gridVertices << " vertices, " << c.gridEdges << " edges\n";
        out << "wifi: model " << m_options.wifiModel << (c.fitted ? " (fitted)" : " (given)") << ", " << c.modelledAccessPoints << " of "
            << c.accessPoints << " access points modelled";
        if (c.empiricAccessPoints > 0) out << " (" << c.empiricAccessPoints << " empiric)";
        if (c.surveyCorrected) out << ", survey-corrected from " << c.surveyPlaces << " places";
        out << ", " << c.meshPredictions << " mesh values";
        if (c.meshMaxPerPoint > 0) out << " (the strongest " << c.meshMaxPerPoint << " per vertex of " << c.meshPredictionsAboveThreshold << ")";
        if (m_options.includeGrid) {
            out << ", " << c.gridPredictions << " grid values";
            if (c.gridMaxPerPoint > 0) out << " (the strongest " << c.gridMaxPerPoint << " per vertex of " << c.gridPredictionsAboveThreshold << ")";
        }
        out << '\n';
        out << "beacons: " << c.beacons << ", places: " << c.places << ", walls: " << c.walls << '\n';
        if (!m_noTimings) {
            double total = 0.0;
            out << "times:\n";
            for (const MapBuildStageTime& t : result.timings) {
                out << "  " << t.stage << "  " << seconds(t.seconds) << " s\n";
                total += t.seconds;
            }
            out << "  total  " << seconds(total) << " s\n";
        }
    }

    void printJsonSummary(std::ostream& out, const Building& building, const MapBuildResult& result) const {
        const MapBuildCounts& c = result.counts;
        nlohmann::ordered_json report;
        report["file"] = m_file;
        report["output"] = m_output;
        report["building"] = building.id;
        report["bytes"] = result.bundle.size();
        nlohmann::ordered_json chunks = nlohmann::ordered_json::array();
        for (const MapBuildChunkSize& chunk : result.chunks) chunks.push_back({{"id", chunk.id}, {"bytes", chunk.bytes}});
        report["chunks"] = chunks;
        report["counts"] = {{"floors", c.floors},
                            {"meshVertices", c.meshVertices},
                            {"meshTriangles", c.meshTriangles},
                            {"elevatorStops", c.elevatorStops},
                            {"gridVertices", c.gridVertices},
                            {"gridEdges", c.gridEdges},
                            {"accessPoints", c.accessPoints},
                            {"modelledAccessPoints", c.modelledAccessPoints},
                            {"empiricAccessPoints", c.empiricAccessPoints},
                            {"wifiFitted", c.fitted},
                            {"surveyCorrected", c.surveyCorrected},
                            {"surveyPlaces", c.surveyPlaces},
                            {"meshPredictions", c.meshPredictions},
                            {"gridPredictions", c.gridPredictions},
                            {"meshPredictionsAboveThreshold", c.meshPredictionsAboveThreshold},
                            {"gridPredictionsAboveThreshold", c.gridPredictionsAboveThreshold},
                            {"meshMaxPerPoint", c.meshMaxPerPoint},
                            {"gridMaxPerPoint", c.gridMaxPerPoint},
                            {"beacons", c.beacons},
                            {"places", c.places},
                            {"walls", c.walls}};
        nlohmann::ordered_json parameters = nlohmann::ordered_json::object();
        for (const auto& [key, value] : result.parameters) parameters[key] = value;
        report["parameters"] = parameters;
        report["warnings"] = countSeverity(result.diagnostics, Severity::Warning);
        if (!m_noTimings) {
            nlohmann::ordered_json timings = nlohmann::ordered_json::array();
            for (const MapBuildStageTime& t : result.timings) timings.push_back({{"stage", t.stage}, {"seconds", t.seconds}});
            report["timings"] = timings;
        }
        printJson(out, report);
    }

    std::string m_file;
    std::string m_output;
    MapBuildOptions m_options;
    bool m_noGrid = false;
    bool m_grid = false;
    double m_budgetMib = static_cast<double>(MapBuildOptions{}.predictionBudgetBytes) / 1048576.0;
    bool m_noEmpiricFallback = false;
    std::string m_surveyCorrection = "on";
    bool m_noTimings = false;
    bool m_json = false;
    ResourceLimits m_limits;
};

}  // namespace

std::unique_ptr<Command> makeBuildCommand() { return std::make_unique<BuildCommand>(); }

}  // namespace libfloor::cli
