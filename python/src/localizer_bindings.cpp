// SPDX-License-Identifier: Apache-2.0
// Localizer for Python: push events one by one (an app's loop) and read the estimate and the
// particles as NumPy arrays; replay() runs a whole log the way `floor-localize replay` does (the
// same defaults, the same scoring against the log's ground truth), so their figures agree.

#include "bindings.hpp"
#include "opened_bundle.hpp"
#include "read_log.hpp"

#include <libfloor_rt/evaluation/track_evaluation.hpp>
#include <libfloor_rt/evaluation/truth_points.hpp>
#include <libfloor_rt/localizer/localizer.hpp>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <iterator>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <tuple>

namespace py = pybind11;

namespace libfloor::rt::python {

namespace {

// The columns of an estimate row and of a particle row.
constexpr const char* kEstimateColumns[] = {"t_ms", "x", "y", "z", "floor", "heading", "sigma_m", "floor_probability",
                                            "effective_sample_size", "lost", "fixed"};
constexpr const char* kParticleColumns[] = {"x", "y", "z", "heading", "weight", "floor"};
constexpr std::size_t kEstimateWidth = std::size(kEstimateColumns);

void writeEstimate(const PositionEstimate& e, double* row) {
    const double values[kEstimateWidth] = {static_cast<double>(e.tMs), e.x, e.y, e.z, static_cast<double>(e.floor), e.heading,
                                           e.sigmaM, e.floorProbability, e.effectiveSampleSize, e.lost ? 1.0 : 0.0,
                                           e.fixed ? 1.0 : 0.0};
    std::copy(std::begin(values), std::end(values), row);
}

py::array_t<double> estimateRows(const std::vector<PositionEstimate>& estimates) {
    py::array_t<double> out({static_cast<py::ssize_t>(estimates.size()), static_cast<py::ssize_t>(kEstimateWidth)});
    double* data = out.mutable_data();
    for (std::size_t i = 0; i < estimates.size(); ++i) writeEstimate(estimates[i], data + i * kEstimateWidth);
    return out;
}

// The keyword arguments shared by Localizer() and replay(); defaults are floor-localize replay's.
LocalizerConfig configOf(std::size_t particles, std::uint64_t seed, unsigned threads, const std::string& transition,
                         const std::string& estimator, double wifiReseed) {
    LocalizerConfig config;
    if (particles == 0) throw py::value_error("particles must be at least 1");
    if (transition != "mesh" && transition != "grid") throw py::value_error("transition '" + transition + "': mesh or grid");
    if (estimator != "cluster" && estimator != "mean") throw py::value_error("estimator '" + estimator + "': cluster or mean");
    if (!(wifiReseed >= 0.0 && wifiReseed <= 0.5)) throw py::value_error("wifi_reseed must lie in [0, 0.5]");
    config.particleCount = particles;
    config.seed = seed;
    config.threads = threads;
    config.transition = transition == "grid" ? TransitionModel::GridRandomWalk : TransitionModel::Mesh;
    config.estimator = estimator == "mean" ? EstimatorKind::WeightedMean : EstimatorKind::BestCluster;
    config.wifiReseedShare = wifiReseed;
    return config;
}

class PyLocalizer {
public:
    PyLocalizer(std::shared_ptr<const OpenedBundle> bundle, const LocalizerConfig& config)
        : m_bundle(std::move(bundle)), m_localizer(std::make_unique<Localizer>(m_bundle->map, config)) {
        if (m_localizer->status() != Status::Ok) throw py::value_error(m_bundle->path + ": " + m_localizer->detail());
    }

    void startAt(double x, double y, int floor, std::optional<double> heading, double radius) {
        if (m_localizer->startAt(x, y, floor, heading, radius) != Status::Ok)
            throw py::value_error("start (" + std::to_string(x) + ", " + std::to_string(y) + ") on floor " +
                                  std::to_string(floor) + ": " + m_localizer->detail());
    }
    void startUniform() { m_localizer->startUniform(); }
    bool push(const PyEvent& event) { return m_localizer->push(event.event); }

    // Every event of the log; one estimate row per update it completed.
    py::array_t<double> pushLog(const ReadLog& log) {
        std::vector<PositionEstimate> rows;
        {
            py::gil_scoped_release release;
            for (const SensorEvent& e : log.log.events)
                if (m_localizer->push(e)) rows.push_back(m_localizer->estimate());
        }
        return estimateRows(rows);
    }

    py::object estimate() const {
        const PositionEstimate& e = m_localizer->estimate();
        if (!e.valid) return py::none();
        py::array_t<double> out(static_cast<py::ssize_t>(kEstimateWidth));
        writeEstimate(e, out.mutable_data());
        return std::move(out);
    }

    py::array_t<double> particles() const {
        const auto particles = m_localizer->particles();
        constexpr std::size_t width = std::size(kParticleColumns);
        py::array_t<double> out({static_cast<py::ssize_t>(particles.size()), static_cast<py::ssize_t>(width)});
        double* row = out.mutable_data();
        for (const Particle& p : particles) {
            const double values[width] = {p.x, p.y, p.z, p.heading, p.weight, static_cast<double>(p.floor)};
            row = std::copy(std::begin(values), std::end(values), row);
        }
        return out;
    }

    std::uint64_t updateCount() const { return m_localizer->updateCount(); }

private:
    std::shared_ptr<const OpenedBundle> m_bundle;  // the map the localizer reads
    std::unique_ptr<Localizer> m_localizer;
};

py::dict replay(const std::shared_ptr<const OpenedBundle>& bundle, const ReadLog& log,
                std::optional<std::tuple<double, double, int>> start, const LocalizerConfig& config) {
    PyLocalizer localizer(bundle, config);
    if (start) localizer.startAt(std::get<0>(*start), std::get<1>(*start), std::get<2>(*start), std::nullopt, 1.0);
    const py::array_t<double> estimates = localizer.pushLog(log);

    // Scored as floor-localize replay scores: the log's truth in bundle floor indices.
    const auto rows = estimates.unchecked<2>();
    std::vector<TrackPoint> track;
    for (py::ssize_t i = 0; i < rows.shape(0); ++i)
        track.push_back({static_cast<std::int64_t>(rows(i, 0)), rows(i, 1), rows(i, 2), static_cast<int>(rows(i, 4)), rows(i, 9) != 0.0,
                         rows(i, 10) != 0.0});
    const TruthPoints truth = truthPointsOf(groundTruthOf(log.log),
                                            truthFloorIndices(bundle->bundle.metadata(), truthFloorNumberingOf(log.format)),
                                            bundle->map.geo);
    const TrackEvaluation ev = evaluateTrack(track, truth.points);

    py::dict out;
    out["estimates"] = estimates;
    py::array_t<double> errors({static_cast<py::ssize_t>(ev.points.size()), py::ssize_t{3}});
    auto e = errors.mutable_unchecked<2>();
    for (std::size_t i = 0; i < ev.points.size(); ++i) {
        const PointError& p = ev.points[i];
        e(i, 0) = static_cast<double>(p.tMs);
        e(i, 1) = p.errorM;
        e(i, 2) = p.floorKnown ? (p.floorHit ? 1.0 : 0.0) : std::numeric_limits<double>::quiet_NaN();
    }
    out["errors"] = errors;
    out["updates"] = rows.shape(0);
    if (ev.points.empty()) {
        out["ground_truth"] = py::none();
    } else {
        py::dict figures;
        figures["points"] = ev.points.size();
        figures["points_before_fix"] = ev.pointsBeforeFix;
        figures["median_m"] = ev.medianM;
        figures["p75_m"] = ev.p75M;
        figures["p90_m"] = ev.p90M;
        figures["mean_m"] = ev.meanM;
        figures["max_m"] = ev.maxM;
        figures["floor_hit_rate"] = ev.floorHitRate;
        figures["lost_share"] = ev.lostShare;
        figures["ipin_score_m"] = ev.ipinScoreM;
        out["ground_truth"] = figures;
    }
    return out;
}

}  // namespace

void bindLocalizer(py::module_& m) {
    py::tuple estimateColumns(kEstimateWidth), particleColumns(std::size(kParticleColumns));
    for (std::size_t i = 0; i < kEstimateWidth; ++i) estimateColumns[i] = kEstimateColumns[i];
    for (std::size_t i = 0; i < std::size(kParticleColumns); ++i) particleColumns[i] = kParticleColumns[i];
    m.attr("ESTIMATE_COLUMNS") = estimateColumns;
    m.attr("PARTICLE_COLUMNS") = particleColumns;

    py::class_<PyLocalizer>(m, "Localizer",
                            "The particle-filter localizer on a bundle; defaults are floor-localize replay's")
        .def(py::init([](std::shared_ptr<OpenedBundle> bundle, std::size_t particles, std::uint64_t seed, unsigned threads,
                         const std::string& transition, const std::string& estimator, double wifiReseed) {
                 return PyLocalizer(std::move(bundle), configOf(particles, seed, threads, transition, estimator, wifiReseed));
             }),
             py::arg("bundle"), py::kw_only(), py::arg("particles") = 5000, py::arg("seed") = 1, py::arg("threads") = 1,
             py::arg("transition") = "mesh", py::arg("estimator") = "cluster", py::arg("wifi_reseed") = 0.02)
        .def("start_at", &PyLocalizer::startAt, py::arg("x"), py::arg("y"), py::arg("floor"), py::arg("heading") = py::none(),
             py::arg("radius") = 1.0, "A known start within radius metres of (x, y) on a floor index; ValueError when not walkable")
        .def("start_uniform", &PyLocalizer::startUniform)
        .def("push", &PyLocalizer::push, py::arg("event"), "One event, in time order; True when it completed a filter update")
        .def("push_log", &PyLocalizer::pushLog, py::arg("log"),
             "Every event of a Log; the estimates of the updates, one row each (ESTIMATE_COLUMNS)")
        .def_property_readonly("estimate", &PyLocalizer::estimate,
                               "The current estimate as one row of ESTIMATE_COLUMNS, None before the first update")
        .def_property_readonly("particles", &PyLocalizer::particles, "n x 6 array, columns PARTICLE_COLUMNS")
        .def_property_readonly("update_count", &PyLocalizer::updateCount);

    m.def(
        "replay",
        [](std::shared_ptr<OpenedBundle> bundle, const ReadLog& log, std::optional<std::tuple<double, double, int>> start,
           std::size_t particles, std::uint64_t seed, unsigned threads, const std::string& transition, const std::string& estimator,
           double wifiReseed) {
            return replay(bundle, log, start, configOf(particles, seed, threads, transition, estimator, wifiReseed));
        },
        py::arg("bundle"), py::arg("log"), py::kw_only(), py::arg("start") = py::none(), py::arg("particles") = 5000,
        py::arg("seed") = 1, py::arg("threads") = 1, py::arg("transition") = "mesh", py::arg("estimator") = "cluster",
        py::arg("wifi_reseed") = 0.02,
        "A log through a fresh Localizer, scored like floor-localize replay: a dict of estimates (rows of "
        "ESTIMATE_COLUMNS), errors (per scored truth point: t_ms, error_m, floor hit 1/0 or NaN), updates, and "
        "ground_truth (median_m, p75_m, p90_m, mean_m, max_m, floor_hit_rate, lost_share, ipin_score_m, points, "
        "points_before_fix: truth points before the first fix, not scored; None "
        "without truth). start: (x, y, floor index), default unknown");
}

}  // namespace libfloor::rt::python
