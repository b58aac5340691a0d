// SPDX-License-Identifier: GPL-3.0-or-later
// `mapcompiler plan FILE [--accuracy-svg DIR] [--json]
//                  [--add-beacons N] [--add-aps N] [--mount walls|ceiling] [-o OUT]
//                  [--survey] [--survey-svg DIR] [--survey-places N] [--survey-spacing M]`:
// the expected-accuracy map of a building (libfloor/plan/accuracy_map.hpp), computed from the
// bundle `build` would write: per floor the area-weighted median and p90 of the bound and the
// share of area within the target, one SVG per floor. With --add-beacons/--add-aps, the greedy
// placement (libfloor/plan/device_placement.hpp): OUT gets a copy of the building with the
// devices tagged "proposed", the figures are printed before and after, the pictures show the map
// with the devices. With --survey or --survey-svg, the survey plan (libfloor/plan/survey_plan.hpp)
// of the building as it is: where a reference would most reduce the radio map's variance, the
// places to measure and one route through them over every floor (joined by the router through
// stairs and elevators, its floor changes marked), one <floor>.survey.svg per floor.
#include "building_files.hpp"
#include "command_error.hpp"
#include "commands.hpp"
#include "output.hpp"
#include "relative_paths.hpp"
#include "resource_limits.hpp"

#include <libfloor/bundle/map_build.hpp>
#include <libfloor/io/atomic_file.hpp>
#include <libfloor/io/number_format.hpp>
#include <libfloor/plan/accuracy_map.hpp>
#include <libfloor/plan/accuracy_svg.hpp>
#include <libfloor/plan/device_placement.hpp>
#include <libfloor/plan/survey_plan.hpp>
#include <libfloor/plan/survey_svg.hpp>

#include <libfloor_rt/map_bundle.hpp>

#include <CLI/CLI.hpp>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <new>
#include <optional>

namespace libfloor::cli {

namespace {

std::string metres(double value) { return libfloor::formatNumber(value, 2); }

std::string percent(double share) { return libfloor::formatNumber(100.0 * share, 1); }

// Floor ids become file names: anything but letters, digits, '.', '_' and '-' becomes '_'.
std::string fileNameOf(const std::string& floorId) {
    std::string name;
    for (char c : floorId) {
        const bool safe = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-' ||
                          (c == '.' && !name.empty());
        name += safe ? c : '_';
    }
    return name.empty() ? "_" : name;
}

class PlanCommand : public Command {
public:
    CLI::App* declare(CLI::App& parent) override {
        CLI::App* app = parent.add_subcommand("plan", "Expected-accuracy map of a building (deployment planning)");
        app->add_option("file", m_file, "The *.floorplan.json to plan for")->required();
        app->add_option("--accuracy-svg", m_svgDir, "Folder to write one <floor>.accuracy.svg per floor into");
        app->add_option("--target", m_options.targetM, "Accuracy target, metres (the share of area within it)")
            ->capture_default_str();
        app->add_option("--scan-sigma", m_options.scanSigmaDb, "Scan noise around the true mean, dB")->capture_default_str();
        app->add_option("--model-sigma", m_options.modelSigmaDb,
                        "The radio map's error where the bundle stores no sigma (no survey correction), dB")
            ->capture_default_str();
        app->add_option("--detection", m_options.detectionDbm, "Weakest Wi-Fi reading a phone reports, dBm")->capture_default_str();
        app->add_option("--add-beacons", m_placement.beacons, "Beacons to propose (greedy, each most lowering its floor's p90)")
            ->capture_default_str();
        app->add_option("--add-aps", m_placement.accessPoints, "Access points to propose, after the beacons")
            ->capture_default_str();
        app->add_option("--mount", m_mount, "Where proposed devices go: along the walls or under the ceiling")
            ->check(CLI::IsMember({"walls", "ceiling"}))
            ->capture_default_str();
        app->add_option("-o,--output", m_output, "The *.floorplan.json to write with the proposed devices (may be FILE)");
        app->add_flag("--survey", m_survey, "Plan a walk-through survey: places to measure and a route through them");
        app->add_option("--survey-svg", m_surveySvgDir, "Folder to write one <floor>.survey.svg per floor into (implies --survey)");
        app->add_option("--survey-places", m_surveyOptions.places, "Survey places to choose over the building")
            ->capture_default_str();
        app->add_option("--survey-spacing", m_surveyOptions.spacingM, "Least distance between survey places on a floor, metres")
            ->capture_default_str();
        app->add_option("--survey-length-scale", m_surveyOptions.lengthScaleM,
                        "Correlation length of the radio map's error when the build fitted no survey correction, metres")
            ->capture_default_str();
        app->add_flag("--json", m_json, "Print the figures as one JSON object");
        addResourceLimitOptions(*app, m_limits);
        return app;
    }

    void setup() override {
        std::string problem = checkAccuracyMapOptions(m_options);
        if (!problem.empty()) throw UsageError("plan: " + problem);
        m_placement.mount = m_mount == "ceiling" ? DeviceMount::Ceiling : DeviceMount::Walls;
        problem = checkPlacementOptions(m_placement);
        if (!problem.empty()) throw UsageError("plan: " + problem);
        const bool placing = m_placement.beacons + m_placement.accessPoints > 0;
        if (placing && m_output.empty()) throw UsageError("plan: --add-beacons and --add-aps need -o OUT.floorplan.json");
        if (!placing && !m_output.empty()) throw UsageError("plan: -o needs --add-beacons or --add-aps");
        problem = checkSurveyPlanOptions(m_surveyOptions);
        if (!problem.empty()) throw UsageError("plan: " + problem);
        if (!m_surveySvgDir.empty()) m_survey = true;
        checkResourceLimits(m_limits, "plan");
    }

    ExitCode run(Streams& streams) override {
        return runWithinLimits(m_limits, "plan", "no plan written", streams.err,
                               [&](ResourceGuard& guard) { return runGuarded(streams, guard); });
    }

private:
    ExitCode runGuarded(Streams& streams, ResourceGuard& guard) {
        guard.enterStage("read");
        const Building building = loadBuildingOrFail(m_file, streams.err);
        const MapBuildResult built = buildMapBundle(building, {}, [&](const MapBuildProgress& p) {
            if (!p.intermediate && !p.done)
                guard.enterStage("build [" + std::to_string(p.index + 1) + "/" + std::to_string(p.count) + "] " + std::string(p.stage));
        });
        auto held = guard.holdOutput();
        printDiagnostics(streams.err, built.diagnostics, m_file);
        if (!built.ok) {
            if (hasErrorWithCode(built.diagnostics, "build-out-of-memory")) guard.reportOutOfMemory();
            const ExitCode code = exitCodeFor(built.diagnostics);
            throw CommandFailure(code == ExitCode::Ok ? ExitCode::InvalidInput : code, "plan: the building does not compile");
        }
        held.unlock();
        guard.enterStage("accuracy model");
        rt::MapBundle bundle;
        if (bundle.open(built.bundle) != rt::Status::Ok)
            throw CommandFailure(ExitCode::InternalError, "plan: the compiled bundle does not open: " + bundle.detail());
        const AccuracyModel model = prepareAccuracyModel(bundle, m_options);
        std::vector<Diagnostic> diagnostics = radioDiagnostics(building, model);
        std::optional<SurveyPlan> survey;
        if (m_survey) {
            guard.enterStage("survey plan");
            survey = planSurvey(bundle, model, surveyPriorOf(built.survey), m_surveyOptions);
            const std::vector<Diagnostic> routed = routeDiagnostics(building, *survey);
            diagnostics.insert(diagnostics.end(), routed.begin(), routed.end());
            if (!m_surveySvgDir.empty()) {
                // Complete files only: the watchdog waits while they are written.
                const auto writing = guard.holdOutput();
                writeSurveyPictures(bundle, model, *survey);
            }
        }
        const SurveyPlan* surveyShown = survey ? &*survey : nullptr;
        if (m_output.empty()) {
            guard.enterStage("accuracy map");
            const AccuracyMap map = evaluateAccuracy(model);
            // The plan is complete: it is written whatever the clock says.
            held.lock();
            guard.disarm(held);
            printDiagnostics(streams.err, diagnostics, m_file);
            if (!m_svgDir.empty()) writePictures(bundle, model, map, {});
            if (m_json) printJsonReport(streams.out, building, model, map, nullptr, surveyShown);
            else printTextReport(streams.out, building, model, map, nullptr, surveyShown);
            return ExitCode::Ok;
        }
        guard.enterStage("device placement");
        const PlacementResult placed = proposeDevices(building, model, m_placement);
        held.lock();
        guard.disarm(held);
        diagnostics.insert(diagnostics.end(), placed.diagnostics.begin(), placed.diagnostics.end());
        printDiagnostics(streams.err, diagnostics, m_file);
        Building proposed = withProposedDevices(building, placed.devices, m_placement);
        relocateBackgrounds(proposed, m_file, m_output);
        saveBuildingOrFail(proposed, m_output);
        std::vector<PlannedDevice> shown;
        for (const ProposedDevice& d : placed.devices)
            shown.push_back({d.id, d.beacon, static_cast<std::uint16_t>(d.floor), {d.position.x, d.position.y}});
        if (!m_svgDir.empty()) writePictures(bundle, model, placed.after, shown);
        if (m_json) printJsonReport(streams.out, building, model, placed.after, &placed, surveyShown);
        else printTextReport(streams.out, building, model, placed.after, &placed, surveyShown);
        return ExitCode::Ok;
    }

    static SurveyPrior surveyPriorOf(const MapBuildSurvey& survey) {
        SurveyPrior prior;
        for (const MapBuildSurvey::Place& p : survey.places) prior.places.push_back({p.floor, {p.x, p.y}});
        prior.fitted = survey.corrected;
        prior.lengthScale = survey.lengthScale;
        prior.signalVariance = survey.signalVariance;
        prior.noiseVariance = survey.noiseVariance;
        return prior;
    }

    // A warning per leg of the survey route the router does not find a way for.
    static std::vector<Diagnostic> routeDiagnostics(const Building& building, const SurveyPlan& plan) {
        std::vector<Diagnostic> out;
        for (const SurveyLeg& leg : plan.route.legs) {
            if (leg.routed) continue;
            const SurveyPlace &a = plan.places[leg.from], &b = plan.places[leg.to];
            Diagnostic d;
            d.severity = Severity::Warning;
            d.code = "plan-survey-unrouted";
            d.elementId = building.floors[a.floor].id;
            d.pointer = "/floors/" + std::to_string(a.floor);
            d.message = "the router finds no way from survey place " + std::to_string(leg.from + 1) + " (floor '" +
                        building.floors[a.floor].id + "') to place " + std::to_string(leg.to + 1) + " (floor '" +
                        building.floors[b.floor].id + "'): the survey route is in parts and its length counts the routed legs only";
            d.hint = "connect the walkable areas (doors, openings, stairs, elevators) or survey the parts separately";
            out.push_back(std::move(d));
        }
        return out;
    }

    void writeSurveyPictures(const rt::MapBundle& bundle, const AccuracyModel& model, const SurveyPlan& plan) const {
        std::error_code error;
        std::filesystem::create_directories(m_surveySvgDir, error);
        if (error)
            throw CommandFailure(ExitCode::IoError, "plan: cannot create the folder " + m_surveySvgDir + ": " + error.message());
        for (std::uint16_t f = 0; f < model.floorIds.size(); ++f) {
            const std::string path =
                (std::filesystem::path(m_surveySvgDir) / (fileNameOf(model.floorIds[f]) + ".survey.svg")).string();
            std::string message;
            if (!writeFileAtomically(path, surveySvg(bundle, model, plan, f), &message))
                throw CommandFailure(ExitCode::IoError, "plan: " + message);
        }
    }

    // Warnings for a building or floor no transmitter is heard on: its bound is the geometry's alone.
    static std::vector<Diagnostic> radioDiagnostics(const Building& building, const AccuracyModel& model) {
        std::vector<Diagnostic> out;
        if (model.accessPointsHeard + model.beaconsHeard == 0) {
            Diagnostic d;
            d.severity = Severity::Warning;
            d.code = "plan-no-radio";
            d.elementId = building.id;
            d.pointer = "/accessPoints";
            d.message = "no access point or beacon is heard anywhere in the building: the accuracy map is the walkable "
                        "geometry's alone";
            d.hint = "give the access points known positions (floor and x, y, z) or models, or add beacons";
            out.push_back(std::move(d));
            return out;
        }
        std::vector<bool> heard(model.floorIds.size(), false);
        for (std::size_t t = 0; t < model.radio.size(); ++t)
            if (model.radio[t][0] + model.radio[t][2] > 0.0) heard[model.floor[t]] = true;
        for (std::size_t f = 0; f < heard.size(); ++f) {
            if (heard[f]) continue;
            Diagnostic d;
            d.severity = Severity::Warning;
            d.code = "plan-floor-unheard";
            d.elementId = model.floorIds[f];
            d.pointer = "/floors/" + std::to_string(f);
            d.message = "no access point or beacon is heard on floor '" + model.floorIds[f] +
                        "': its accuracy map is the walkable geometry's alone";
            d.hint = "add access points or beacons on or near this floor (mapcompiler plan --add-aps/--add-beacons)";
            out.push_back(std::move(d));
        }
        return out;
    }

    void writePictures(const rt::MapBundle& bundle, const AccuracyModel& model, const AccuracyMap& map,
                       const std::vector<PlannedDevice>& proposed) const {
        std::error_code error;
        std::filesystem::create_directories(m_svgDir, error);
        if (error) throw CommandFailure(ExitCode::IoError, "plan: cannot create the folder " + m_svgDir + ": " + error.message());
        for (std::uint16_t f = 0; f < model.floorIds.size(); ++f) {
            const std::string path = (std::filesystem::path(m_svgDir) / (fileNameOf(model.floorIds[f]) + ".accuracy.svg")).string();
            std::string message;
            if (!writeFileAtomically(path, accuracySvg(bundle, model, map, f, proposed), &message))
                throw CommandFailure(ExitCode::IoError, "plan: " + message);
        }
    }

    static void printSurveyText(std::ostream& out, const Building& building, const SurveyPlan& plan) {
        const SurveyPrior& p = plan.prior;
        out << "survey: " << p.places.size() << " places so far, radio-map error " << (p.fitted ? "as the build fitted it" : "assumed")
            << " (length scale " << metres(p.lengthScale) << " m, sigma " << metres(std::sqrt(p.signalVariance)) << " dB, noise "
            << metres(std::sqrt(p.noiseVariance)) << " dB)\n";
        for (const SurveyFloorFigures& f : plan.floors)
            out << "  " << f.floorId << "  variance summed over access points " << libfloor::formatNumber(f.varianceBeforeDb2, 3) << " -> "
                << libfloor::formatNumber(f.varianceAfterDb2, 3) << " dB2 (area mean)\n";
        out << "places to measure, in the order chosen:\n";
        for (std::size_t i = 0; i < plan.places.size(); ++i) {
            const SurveyPlace& s = plan.places[i];
            out << "  " << (i + 1) << "  " << building.floors[s.floor].id << " at (" << metres(s.position.x) << ", "
                << metres(s.position.y) << "): variance -" << libfloor::formatNumber(s.reductionDb2, 3) << " dB2\n";
        }
        const SurveyRoute& r = plan.route;
        if (r.order.empty()) return;
        out << "route: " << metres(r.lengthM) << " m" << (r.complete ? "" : " (in parts)") << " through floor"
            << (r.floors.size() > 1 ? "s" : "");
        for (std::size_t k = 0; k < r.floors.size(); ++k) out << (k ? " -> " : " ") << building.floors[r.floors[k]].id;
        out << ", places";
        for (std::size_t i : r.order) out << " " << (i + 1);
        out << "\n";
        for (const SurveyFloorChange& c : r.floorChanges)
            out << "  " << building.floors[c.fromFloor].id << " -> " << building.floors[c.toFloor].id << " between places "
                << (r.legs[c.leg].from + 1) << " and " << (r.legs[c.leg].to + 1) << ": " << rt::toString(c.move)
                << (c.via.empty() ? "" : " '" + c.via + "'") << " from (" << metres(c.from.x) << ", " << metres(c.from.y) << ") to ("
                << metres(c.to.x) << ", " << metres(c.to.y) << ")\n";
    }

    static nlohmann::ordered_json surveyJson(const Building& building, const SurveyPlan& plan) {
        const SurveyPrior& p = plan.prior;
        nlohmann::ordered_json floors = nlohmann::ordered_json::array();
        for (const SurveyFloorFigures& f : plan.floors)
            floors.push_back({{"floor", f.floorId},
                              {"accessPointsHeard", f.accessPointsHeard},
                              {"varianceBeforeDb2", f.varianceBeforeDb2},
                              {"varianceAfterDb2", f.varianceAfterDb2}});
        nlohmann::ordered_json places = nlohmann::ordered_json::array();
        for (const SurveyPlace& s : plan.places)
            places.push_back({{"floor", building.floors[s.floor].id},
                              {"position", {s.position.x, s.position.y}},
                              {"varianceReductionDb2", s.reductionDb2}});
        const SurveyRoute& r = plan.route;
        nlohmann::ordered_json legs = nlohmann::ordered_json::array();
        // The legs' points joined, in pieces of one floor each (a new piece where the route
        // changes floor; a stair's own points count with its lower floor).
        nlohmann::ordered_json polyline = nlohmann::ordered_json::array();
        for (const SurveyLeg& leg : r.legs) {
            legs.push_back({{"from", leg.from}, {"to", leg.to}, {"routed", leg.routed}, {"lengthM", leg.lengthM}});
            for (const rt::RoutePoint& q : leg.points) {
                const std::string& floorId = building.floors[q.floor].id;
                const nlohmann::ordered_json point = {q.x, q.y};
                if (polyline.empty() || polyline.back()["floor"] != floorId)
                    polyline.push_back({{"floor", floorId}, {"points", nlohmann::ordered_json::array()}});
                nlohmann::ordered_json& points = polyline.back()["points"];
                if (points.empty() || points.back() != point) points.push_back(point);
            }
        }
        nlohmann::ordered_json changes = nlohmann::ordered_json::array();
        for (const SurveyFloorChange& c : r.floorChanges)
            changes.push_back({{"leg", c.leg},
                               {"fromFloor", building.floors[c.fromFloor].id},
                               {"toFloor", building.floors[c.toFloor].id},
                               {"move", std::string(rt::toString(c.move))},
                               {"via", c.via},
                               {"from", {c.from.x, c.from.y}},
                               {"to", {c.to.x, c.to.y}}});
        nlohmann::ordered_json routeFloors = nlohmann::ordered_json::array();
        for (std::uint16_t f : r.floors) routeFloors.push_back(building.floors[f].id);
        nlohmann::ordered_json route = {{"lengthM", r.lengthM}, {"complete", r.complete}, {"floors", routeFloors},
                                        {"order", r.order},     {"legs", legs},           {"floorChanges", changes},
                                        {"polyline", polyline}};
        return {{"fitted", p.fitted},
                {"lengthScaleM", p.lengthScale},
                {"signalSigmaDb", std::sqrt(p.signalVariance)},
                {"noiseSigmaDb", std::sqrt(p.noiseVariance)},
                {"placesSoFar", p.places.size()},
                {"floors", floors},
                {"places", places},
                {"route", route}};
    }

    void printTextReport(std::ostream& out, const Building& building, const AccuracyModel& model, const AccuracyMap& map,
                         const PlacementResult* placed, const SurveyPlan* survey) const {
        out << "building: " << building.id << ", " << model.accessPointsHeard << " access points and " << model.beaconsHeard
            << " beacons heard\n";
        const auto printFloors = [&](const char* title, const AccuracyMap& figures) {
            out << title << " (RMS horizontal bound, area-weighted), target " << metres(figures.targetM) << " m:\n";
            for (const FloorAccuracy& f : figures.floors)
                out << "  " << f.floorId << "  median " << metres(f.medianM) << " m, p90 " << metres(f.p90M) << " m, "
                    << percent(f.shareUnderTarget) << " % within target (" << metres(f.areaM2) << " m2)\n";
        };
        if (!placed) {
            printFloors("expected accuracy", map);
            if (survey) printSurveyText(out, building, *survey);
            return;
        }
        printFloors("expected accuracy before", placed->before);
        out << "proposed (" << placed->beaconCandidates << " beacon and " << placed->accessPointCandidates
            << " access point candidates):\n";
        for (const ProposedDevice& d : placed->devices)
            out << "  " << d.id << "  " << (d.beacon ? "beacon" : "access point") << " on " << building.floors[d.floor].id
                << " at (" << metres(d.position.x) << ", " << metres(d.position.y) << ", " << metres(d.position.z)
                << "): p90 " << metres(d.p90BeforeM) << " -> " << metres(d.p90AfterM) << " m\n";
        printFloors("expected accuracy after", map);
        out << "wrote " << m_output << "\n";
        if (survey) printSurveyText(out, building, *survey);
    }

    void printJsonReport(std::ostream& out, const Building& building, const AccuracyModel& model, const AccuracyMap& map,
                         const PlacementResult* placed, const SurveyPlan* survey) const {
        nlohmann::ordered_json report;
        report["file"] = m_file;
        report["building"] = building.id;
        report["accessPointsHeard"] = model.accessPointsHeard;
        report["beaconsHeard"] = model.beaconsHeard;
        report["targetM"] = map.targetM;
        if (placed) {
            report["before"] = floorsJson(placed->before);
            nlohmann::ordered_json devices = nlohmann::ordered_json::array();
            for (const ProposedDevice& d : placed->devices)
                devices.push_back({{"id", d.id},
                                   {"kind", d.beacon ? "beacon" : "accessPoint"},
                                   {"floor", building.floors[d.floor].id},
                                   {"position", {d.position.x, d.position.y, d.position.z}},
                                   {"p90BeforeM", d.p90BeforeM},
                                   {"p90AfterM", d.p90AfterM}});
            report["proposed"] = devices;
            report["output"] = m_output;
        }
        report["floors"] = floorsJson(map);
        if (survey) report["survey"] = surveyJson(building, *survey);
        printJson(out, report);
    }

    static nlohmann::ordered_json floorsJson(const AccuracyMap& map) {
        nlohmann::ordered_json floors = nlohmann::ordered_json::array();
        for (const FloorAccuracy& f : map.floors)
            floors.push_back({{"floor", f.floorId},
                              {"areaM2", f.areaM2},
                              {"medianM", f.medianM},
                              {"p90M", f.p90M},
                              {"shareUnderTarget", f.shareUnderTarget}});
        return floors;
    }

    std::string m_file;
    std::string m_svgDir;
    std::string m_surveySvgDir;
    SurveyPlanOptions m_surveyOptions;
    bool m_survey = false;
    std::string m_output;
    AccuracyMapOptions m_options;
    PlacementOptions m_placement;
    std::string m_mount = "walls";
    bool m_json = false;
    ResourceLimits m_limits;
};

}  // namespace

std::unique_ptr<Command> makePlanCommand() { return std::make_unique<PlanCommand>(); }

}  // namespace libfloor::cli
