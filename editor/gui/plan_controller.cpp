// SPDX-License-Identifier: GPL-3.0-or-later
#include "gui/plan_controller.hpp"

#include "gui/built_map.hpp"

#include <libfloor/bundle/map_build.hpp>

#include <QtConcurrent>

#include <algorithm>
#include <array>
#include <cmath>

namespace libfloor::editor {

QColor accuracyColour(double boundM) {
    // The stops of libfloor/src/plan/accuracy_svg.cpp, so that the editor and the SVG agree.
    constexpr std::array<std::array<double, 3>, 4> stops{{{26, 150, 65}, {166, 217, 106}, {253, 174, 97}, {215, 25, 28}}};
    const double fraction = boundM / kAccuracyScaleMaxM;
    const double f = std::clamp(std::isfinite(fraction) ? fraction : 1.0, 0.0, 1.0) * 3.0;
    const auto i = std::min(static_cast<std::size_t>(f), std::size_t{2});
    const double t = f - static_cast<double>(i);
    std::array<int, 3> rgb{};
    for (std::size_t k = 0; k < 3; ++k) rgb[k] = static_cast<int>(std::lround(stops[i][k] + t * (stops[i + 1][k] - stops[i][k])));
    return QColor(rgb[0], rgb[1], rgb[2]);
}

std::vector<std::pair<QPolygonF, QColor>> AccuracyOverlay::cells(const std::string& floorId) const {
    const auto it = std::find(floorIds.begin(), floorIds.end(), floorId);
    std::vector<std::pair<QPolygonF, QColor>> out;
    if (it == floorIds.end()) return out;
    const auto floor = static_cast<std::uint16_t>(it - floorIds.begin());
    for (std::size_t t = 0; t < triangles.size(); ++t)
        if (triangleFloor[t] == floor) out.emplace_back(triangles[t], accuracyColour(map.boundM[t]));
    return out;
}

const FloorAccuracy* AccuracyOverlay::figures(const std::string& floorId) const {
    for (const FloorAccuracy& f : map.floors)
        if (f.floorId == floorId) return &f;
    return nullptr;
}

AccuracyOverlay makeAccuracyOverlay(const AccuracyModel& model, AccuracyMap map) {
    AccuracyOverlay overlay;
    overlay.floorIds = model.floorIds;
    overlay.triangleFloor = model.floor;
    overlay.triangles.reserve(model.corners.size());
    for (const auto& corners : model.corners) {
        QPolygonF polygon;
        for (std::uint32_t v : corners) polygon << QPointF(model.vertex[v].x, -model.vertex[v].y);
        overlay.triangles.push_back(std::move(polygon));
    }
    overlay.map = std::move(map);
    return overlay;
}

QColor staleOverlayColour(const QColor& colour) {
    const QColor grey(200, 200, 200);
    return QColor((colour.red() + grey.red()) / 2, (colour.green() + grey.green()) / 2, (colour.blue() + grey.blue()) / 2,
                  colour.alpha());
}

struct PlanController::Outcome {
    bool cancelled = false;
    std::shared_ptr<const AccuracyOverlay> overlay;
    std::shared_ptr<const BuiltMap> source;
    std::shared_ptr<const PlanResult> plan;
    Building building;
};

namespace {

// Null when stopped.
std::shared_ptr<PlanResult> runPlan(const Building& building, const PlacementOptions& options, const AccuracyMapOptions& accuracy,
                                    std::stop_token stop) {
    auto result = std::make_shared<PlanResult>();
    result->options = options;
    // As `mapcompiler plan` does: the default build, the bundle opened as the phone opens it.
    const MapBuildResult built = buildMapBundle(building, {}, {}, stop);
    if (built.cancelled || stop.stop_requested()) return nullptr;
    result->diagnostics = built.diagnostics;
    if (!built.ok) {
        result->message = "The building does not compile; see the issues panel.";
        return result;
    }
    rt::MapBundle bundle;
    if (bundle.open(built.bundle) != rt::Status::Ok) {
        result->message = "The compiled bundle cannot be read back: " + bundle.detail();
        return result;
    }
    const AccuracyModel model = prepareAccuracyModel(bundle, accuracy, stop);
    if (stop.stop_requested()) return nullptr;
    PlacementResult placed = proposeDevices(building, model, options, stop);
    if (placed.cancelled) return nullptr;
    result->diagnostics.insert(result->diagnostics.end(), placed.diagnostics.begin(), placed.diagnostics.end());
    result->devices = std::move(placed.devices);
    result->before = makeAccuracyOverlay(model, std::move(placed.before));
    result->after = makeAccuracyOverlay(model, std::move(placed.after));
    result->ok = true;
    result->message = result->devices.empty() ? "Plan: no device lowers any floor's p90 (see the issues panel)"
                                              : "Plan: " + std::to_string(result->devices.size()) + " devices proposed";
    return result;
}

}  // namespace

PlanController::PlanController(QObject* parent) : QObject(parent) {
    connect(&m_watcher, &QFutureWatcherBase::finished, this, [this] {
        if (m_watcher.future().resultCount() == 0) return;
        const std::shared_ptr<Outcome> outcome = m_watcher.result();
        emit runningChanged(false);
        if (outcome->cancelled) emit cancelled(m_planJob);
        else if (outcome->plan) emit planFinished(outcome->plan, std::move(outcome->building));
        else emit accuracyFinished(outcome->overlay, outcome->source);
    });
}

PlanController::~PlanController() {
    m_stop.request_stop();
    m_watcher.waitForFinished();
}

bool PlanController::isRunning() const { return m_watcher.isRunning(); }

bool PlanController::isPlanRunning() const { return isRunning() && m_planJob; }

void PlanController::cancel() {
    if (isRunning()) m_stop.request_stop();
}

bool PlanController::startAccuracy(std::shared_ptr<const BuiltMap> map, AccuracyMapOptions options) {
    if (isRunning() || !map || !map->ok || !checkAccuracyMapOptions(options).empty()) return false;
    m_stop = std::stop_source();
    m_planJob = false;
    m_watcher.setFuture(QtConcurrent::run([map = std::move(map), options, stop = m_stop.get_token()] {
        auto outcome = std::make_shared<Outcome>();
        const AccuracyModel model = prepareAccuracyModel(map->bundle, options, stop);
        AccuracyMap accuracy = stop.stop_requested() ? AccuracyMap{} : evaluateAccuracy(model, {}, stop);
        if (stop.stop_requested()) {
            outcome->cancelled = true;
            return outcome;
        }
        outcome->overlay = std::make_shared<AccuracyOverlay>(makeAccuracyOverlay(model, std::move(accuracy)));
        outcome->source = map;
        return outcome;
    }));
    emit runningChanged(true);
    return true;
}

bool PlanController::startPlan(Building building, PlacementOptions options, AccuracyMapOptions accuracy) {
    if (isRunning() || !checkPlacementOptions(options).empty() || !checkAccuracyMapOptions(accuracy).empty()) return false;
    m_stop = std::stop_source();
    m_planJob = true;
    m_watcher.setFuture(QtConcurrent::run([building = std::move(building), options, accuracy, stop = m_stop.get_token()]() mutable {
        auto outcome = std::make_shared<Outcome>();
        outcome->plan = runPlan(building, options, accuracy, stop);
        outcome->cancelled = !outcome->plan;
        outcome->building = std::move(building);
        return outcome;
    }));
    emit runningChanged(true);
    return true;
}

void PlanController::waitForFinished() { m_watcher.waitForFinished(); }

}  // namespace libfloor::editor
