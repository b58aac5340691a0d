// SPDX-License-Identifier: GPL-3.0-or-later
#include <libfloor/wifi/model_fitting.hpp>

#include "bounded_least_squares.hpp"
#include "nelder_mead.hpp"
#include "parallel_for.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>

namespace libfloor {
namespace {

// Parameter vector layout: P0, γ, slab attenuation, then one attenuation per obstacle class.
constexpr std::size_t kTxPower = 0;
constexpr std::size_t kExponent = 1;
constexpr std::size_t kSlab = 2;
constexpr std::size_t kFirstWall = 3;
constexpr std::size_t kParameterCount = kFirstWall + kObstacleClassCount;

// The readings of one access point, summed per place (repetitions at a place share features).
struct PlaceSums {
    Vec3 position;
    std::size_t floor = 0;
    double count = 0.0;
    double sum = 0.0;
    double sumSquared = 0.0;
};

struct Problem {
    const WifiEnvironment* environment = nullptr;
    WifiModelTraits traits;
    std::vector<PlaceSums> places;
    int readings = 0;
};

struct Solution {
    PropagationParams params;
    double sse = std::numeric_limits<double>::infinity();
};

std::array<double, kParameterCount> priorValues() {
    const PropagationParams empiric = empiricParams({});
    std::array<double, kParameterCount> prior{};
    prior[kTxPower] = -40.0;
    prior[kExponent] = 2.5;
    prior[kSlab] = empiric.slabAttenuation;
    for (std::size_t c = 0; c < kObstacleClassCount; ++c) prior[kFirstWall + c] = empiric.wallAttenuation[c];
    return prior;
}

// The exact best P0, γ and attenuations for a transmitter at `position`.
Solution solveAt(const Problem& problem, Vec3 position, bool walls, double ridge) {
    const std::array<double, kParameterCount> prior = priorValues();
    const std::size_t n = problem.places.size();
    thread_local std::vector<std::array<double, kParameterCount>> features;
    features.assign(n, {});
    std::array<bool, kParameterCount> used{};
    used[kTxPower] = used[kExponent] = true;
    for (std::size_t i = 0; i < n; ++i) {
        const PlaceSums& p = problem.places[i];
        auto& x = features[i];
        x[kTxPower] = 1.0;
        x[kExponent] = -10.0 * std::log10(std::max(distance(position, p.position), kMinimumDistance));
        if (problem.traits.slabs || walls) {
            const ObstacleCounts counts = problem.environment->countObstacles(position, p.position, walls);
            if (problem.traits.slabs) {
                x[kSlab] = counts.slabs;
                used[kSlab] = used[kSlab] || counts.slabs != 0;
            }
            for (std::size_t c = 0; walls && c < kObstacleClassCount; ++c) {
                x[kFirstWall + c] = counts.walls[c];
                used[kFirstWall + c] = used[kFirstWall + c] || counts.walls[c] != 0;
            }
        }
    }
    std::vector<std::size_t> active;
    for (std::size_t k = 0; k < kParameterCount; ++k) {
        if (used[k]) active.push_back(k);
    }
    const auto m = static_cast<Eigen::Index>(active.size());
    Eigen::MatrixXd h = Eigen::MatrixXd::Zero(m, m);
    Eigen::VectorXd g = Eigen::VectorXd::Zero(m);
    for (std::size_t i = 0; i < n; ++i) {
        const PlaceSums& p = problem.places[i];
        for (Eigen::Index a = 0; a < m; ++a) {
            const double xa = features[i][active[static_cast<std::size_t>(a)]];
            g(a) += xa * p.sum;
            for (Eigen::Index b = 0; b <= a; ++b) h(a, b) += p.count * xa * features[i][active[static_cast<std::size_t>(b)]];
        }
    }
    Eigen::VectorXd lo(m), hi(m), start(m);
    for (Eigen::Index a = 0; a < m; ++a) {
        const std::size_t k = active[static_cast<std::size_t>(a)];
        for (Eigen::Index b = a + 1; b < m; ++b) h(a, b) = h(b, a);
        h(a, a) += ridge;
        g(a) += ridge * prior[k];
        lo(a) = k == kTxPower ? -90.0 : (k == kExponent ? 1.0 : -30.0);
        hi(a) = k == kTxPower ? -10.0 : (k == kExponent ? 6.0 : 0.0);
        start(a) = prior[k];
    }
    const Eigen::VectorXd beta = detail::solveBoundedLeastSquares(h, g, lo, hi, start);

    std::array<double, kParameterCount> values = prior;
    if (!problem.traits.slabs) values[kSlab] = 0.0;
    if (!problem.traits.walls) {
        for (std::size_t c = 0; c < kObstacleClassCount; ++c) values[kFirstWall + c] = 0.0;
    }
    for (Eigen::Index a = 0; a < m; ++a) values[active[static_cast<std::size_t>(a)]] = beta(a);

    Solution s;
    s.params.position = position;
    s.params.txPower = values[kTxPower];
    s.params.exponent = values[kExponent];
    s.params.slabAttenuation = values[kSlab];
    for (std::size_t c = 0; c < kObstacleClassCount; ++c) s.params.wallAttenuation[c] = values[kFirstWall + c];
    s.sse = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        const PlaceSums& p = problem.places[i];
        double prediction = 0.0;
        for (std::size_t k = 0; k < kParameterCount; ++k) {
            if (used[k]) prediction += values[k] * features[i][k];
        }
        // Σ (r − ŷ)² over the readings at this place, from their sums.
        s.sse += p.sumSquared - 2.0 * prediction * p.sum + p.count * prediction * prediction;
    }
    s.sse = std::max(s.sse, 0.0);
    return s;
}

double outsideDistance(const Problem& problem, Vec3 position, const WifiFitOptions& options) {
    if (problem.traits.insideBuilding) return problem.environment->distanceOutside(position);
    const Box3& box = problem.environment->bounds();
    const double margin = options.outsideMargin;
    auto beyond = [](double v, double lo, double hi) { return v < lo ? lo - v : (v > hi ? v - hi : 0.0); };
    return beyond(position.x, box.min.x - margin, box.max.x + margin) +
           beyond(position.y, box.min.y - margin, box.max.y + margin) +
           beyond(position.z, box.min.z - 3.0, box.max.z + 3.0);
}

Solution fitParameterSet(const Problem& problem, const std::optional<Vec3>& knownPosition, const WifiFitOptions& options) {
    if (knownPosition) return solveAt(problem, *knownPosition, problem.traits.walls, options.ridge);
    const WifiEnvironment& env = *problem.environment;
    const double penaltyScale = options.outsidePenalty * problem.readings;
    auto objective = [&](Vec3 position, bool walls) {
        return solveAt(problem, position, walls, options.ridge).sse +
               penaltyScale * outsideDistance(problem, position, options);
    };

    // Global stage: a grid of candidates on every floor.
    const Box3& box = env.bounds();
    const double width = std::max(box.max.x - box.min.x, 1.0);
    const double depth = std::max(box.max.y - box.min.y, 1.0);
    const double spacing = std::max(1.0, std::sqrt(width * depth / std::max(options.candidatesPerFloor, 1)));
    const int columns = std::max(1, static_cast<int>(std::ceil(width / spacing)));
    const int rows = std::max(1, static_cast<int>(std::ceil(depth / spacing)));
    struct Candidate {
        Vec3 position;
        double value = 0.0;
    };
    std::vector<Candidate> candidates;
    const bool globalWalls = problem.traits.walls && options.wallsInGlobalStage;
    for (std::size_t f : env.floorsByElevation()) {
        const double z = env.floorElevation(f) + std::min(options.candidateHeight, std::max(env.floorHeight(f) - 0.2, 0.1));
        for (int r = 0; r < rows; ++r) {
            for (int c = 0; c < columns; ++c) {
                const Vec3 p{box.min.x + (c + 0.5) * width / columns, box.min.y + (r + 0.5) * depth / rows, z};
                if (problem.traits.insideBuilding && !env.floorArea(f).contains(xy(p))) continue;
                candidates.push_back({p, objective(p, globalWalls)});
            }
        }
    }
    if (candidates.empty()) {  // no floor area at all: start from the box centre
        const Vec3 centre = (box.min + box.max) * 0.5;
        candidates.push_back({centre, objective(centre, globalWalls)});
    }
    std::stable_sort(candidates.begin(), candidates.end(),
                     [](const Candidate& a, const Candidate& b) { return a.value < b.value; });
    std::vector<Vec3> starts;
    for (const Candidate& c : candidates) {
        if (static_cast<int>(starts.size()) >= std::max(options.refinedStarts, 1)) break;
        const bool separate = std::all_of(starts.begin(), starts.end(),
                                          [&](Vec3 s) { return distance(s, c.position) >= 2.0 * spacing; });
        if (separate) starts.push_back(c.position);
    }

    // Local stage: Nelder–Mead on the position, the linear part solved exactly at every step.
    Vec3 bestPosition = candidates.front().position;  // starts holds at least this one
    double bestValue = std::numeric_limits<double>::infinity();
    for (Vec3 s : starts) {
        const auto result = detail::minimizeNelderMead(
            [&](const std::array<double, 3>& p) { return objective({p[0], p[1], p[2]}, problem.traits.walls); },
            {s.x, s.y, s.z}, {spacing / 2, spacing / 2, 1.0}, options.maxEvaluations, 0.02);
        if (result.value < bestValue) {
            bestValue = result.value;
            bestPosition = {result.point[0], result.point[1], result.point[2]};
        }
    }
    return solveAt(problem, bestPosition, problem.traits.walls, options.ridge);
}

Problem makeProblem(const WifiEnvironment& env, WifiModelTraits traits, const ObservationSet& set,
                    const std::vector<ApReading>& readings, std::optional<std::size_t> onlyFloor) {
    Problem problem;
    problem.environment = &env;
    problem.traits = traits;
    std::map<std::uint32_t, std::size_t> index;
    for (const ApReading& r : readings) {
        const ObservationPlace& place = set.places[r.place];
        if (onlyFloor && place.floor != *onlyFloor) continue;
        auto [it, inserted] = index.emplace(r.place, problem.places.size());
        if (inserted) problem.places.push_back({place.position, place.floor, 0.0, 0.0, 0.0});
        PlaceSums& sums = problem.places[it->second];
        sums.count += 1.0;
        sums.sum += r.rssi;
        sums.sumSquared += r.rssi * r.rssi;
        ++problem.readings;
    }
    return problem;
}

// Whether readings at these places can carry a fit; distinct positions, not just sources.
int distinctPlaces(const Problem& problem) {
    std::vector<std::array<double, 3>> positions;
    for (const PlaceSums& p : problem.places) positions.push_back({p.position.x, p.position.y, p.position.z});
    std::sort(positions.begin(), positions.end());
    return static_cast<int>(std::unique(positions.begin(), positions.end()) - positions.begin());
}

AccessPointFit fitAccessPoint(const WifiEnvironment& env, const Building& building, const ObservationSet& set,
                              std::size_t apIndex, WifiModelKind kind, const WifiFitOptions& options) {
    const AccessPoint& ap = building.accessPoints[apIndex];
    const WifiModelTraits traits = traitsOf(kind);
    AccessPointFit fit;
    fit.accessPointId = ap.id;
    fit.model.accessPointId = ap.id;
    fit.model.kind = kind;
    fit.model.traits = traits;
    fit.model.perFloor.resize(env.floorCount());
    const Problem all = makeProblem(env, traits, set, set.readings[apIndex], std::nullopt);
    fit.observations = all.readings;
    fit.places = distinctPlaces(all);

    std::optional<Vec3> known;
    if (ap.position && isFinite(*ap.position)) {
        if (const auto floor = env.floorIndex(ap.floor)) known = env.toAbsolute(*floor, *ap.position);
    }
    if (!traits.fitted) {
        if (!known) {
            fit.status = ApFitStatus::NoPosition;
            return fit;
        }
        fit.status = ApFitStatus::Given;
        fit.model.everywhere = empiricParams(*known);
    } else {
        if (fit.observations < options.minObservations) {
            fit.status = ApFitStatus::TooFewObservations;
            return fit;
        }
        if (fit.places < 2) {
            fit.status = ApFitStatus::SinglePlace;
            return fit;
        }
        if (!options.useKnownPositions) known.reset();
        fit.status = ApFitStatus::Fitted;
        fit.model.everywhere = fitParameterSet(all, known, options).params;
        if (traits.perFloor) {
            for (std::size_t f = 0; f < env.floorCount(); ++f) {
                const Problem region = makeProblem(env, traits, set, set.readings[apIndex], f);
                if (region.readings < options.minObservations || distinctPlaces(region) < 2) continue;
                fit.model.perFloor[f] = fitParameterSet(region, known, options).params;
            }
        }
    }
    fit.rmse = evaluateAccessPointModel(env, fit.model, set, apIndex).rmse();
    return fit;
}

}  // namespace

std::string_view toString(ApFitStatus status) {
    switch (status) {
        case ApFitStatus::Fitted: return "fitted";
        case ApFitStatus::Given: return "given";
        case ApFitStatus::TooFewObservations: return "too-few-observations";
        case ApFitStatus::SinglePlace: return "single-place";
        case ApFitStatus::NoPosition: return "no-position";
    }
    return "?";
}

double ResidualStats::rmse() const { return count > 0 ? std::sqrt(sumSquared / count) : 0.0; }

ResidualStats evaluateAccessPointModel(const WifiEnvironment& environment, const AccessPointModel& model,
                                       const ObservationSet& observations, std::size_t accessPointIndex) {
    ResidualStats stats;
    std::map<std::uint32_t, std::optional<double>> predictionAt;  // repetitions share a place
    for (const ApReading& r : observations.readings.at(accessPointIndex)) {
        auto it = predictionAt.find(r.place);
        if (it == predictionAt.end()) {
            const ObservationPlace& place = observations.places[r.place];
            it = predictionAt.emplace(r.place, predictRssi(environment, model, place.floor, place.position)).first;
        }
        if (!it->second) continue;
        const double e = r.rssi - *it->second;
        stats.sumSquared += e * e;
        ++stats.count;
    }
    return stats;
}

WifiModelFit fitWifiModel(const WifiEnvironment& environment, const Building& building,
                          const ObservationSet& training, WifiModelKind kind, const WifiFitOptions& options,
                          const WorkProgress& progress) {
    WifiModelFit fit;
    fit.kind = kind;
    fit.accessPoints.resize(building.accessPoints.size());
    if (environment.floorCount() == 0) {
        for (std::size_t i = 0; i < building.accessPoints.size(); ++i) {
            fit.accessPoints[i].accessPointId = building.accessPoints[i].id;
            fit.accessPoints[i].status = ApFitStatus::NoPosition;
        }
        return fit;
    }
    std::mutex reportMutex;
    std::size_t fittedCount = 0;
    const double total = static_cast<double>(building.accessPoints.size());
    detail::parallelFor(0, building.accessPoints.size(), 1, [&](std::size_t from, std::size_t to) {
        for (std::size_t i = from; i < to; ++i) {
            progress.throwIfStopped();
            fit.accessPoints[i] = fitAccessPoint(environment, building, training, i, kind, options);
            const std::lock_guard lock(reportMutex);
            progress.checkpoint(static_cast<double>(++fittedCount) / total);
        }
    });
    return fit;
}

void applyWifiModelFit(Building& building, const WifiEnvironment& environment, const WifiModelFit& fit,
                       const ObservationSet& training) {
    const std::string name(toString(fit.kind));
    for (std::size_t i = 0; i < fit.accessPoints.size() && i < building.accessPoints.size(); ++i) {
        const AccessPointFit& apFit = fit.accessPoints[i];
        if (!apFit.hasModel()) continue;
        auto& models = building.accessPoints[i].models;
        std::erase_if(models, [&](const WifiModelParams& m) { return m.model == name; });
        if (apFit.model.everywhere) {
            WifiModelParams entry = toWifiModelParams(environment, *apFit.model.everywhere, fit.kind, "");
            entry.rmse = apFit.rmse;
            entry.observations = apFit.observations;
            models.push_back(std::move(entry));
        }
        for (std::size_t f = 0; f < apFit.model.perFloor.size(); ++f) {
            if (!apFit.model.perFloor[f]) continue;
            WifiModelParams entry =
                toWifiModelParams(environment, *apFit.model.perFloor[f], fit.kind, environment.floorId(f));
            // Scored on the readings of its own floor.
            ResidualStats stats;
            for (const ApReading& r : training.readings[i]) {
                const ObservationPlace& place = training.places[r.place];
                if (place.floor != f) continue;
                const double e = r.rssi - predictRssi(environment, *apFit.model.perFloor[f], apFit.model.traits, place.position);
                stats.sumSquared += e * e;
                ++stats.count;
            }
            entry.rmse = stats.rmse();
            entry.observations = stats.count;
            models.push_back(std::move(entry));
        }
    }
}

}  // namespace libfloor
