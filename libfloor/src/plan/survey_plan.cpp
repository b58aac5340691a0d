// SPDX-License-Identifier: GPL-3.0-or-later
#include <libfloor/plan/survey_plan.hpp>

#include <libfloor_rt/routing/router.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace libfloor {

namespace {

// A floor's survey places beyond this many are thinned to every k-th (in survey order) before
// conditioning: the factorisation costs the cube of their count.
constexpr std::size_t kMaxConditioningPlaces = 1500;
// What the tour search charges for a pair the router does not connect.
constexpr double kUnroutedM = 1e9;

bool positiveFinite(double v) { return std::isfinite(v) && v > 0.0; }

// Matérn 3/2 covariance at distance d.
double matern32(double d, double lengthScale, double signalVariance) {
    const double r = std::sqrt(3.0) * d / lengthScale;
    return signalVariance * (1.0 + r) * std::exp(-r);
}

double planeDistance(Vec2 a, Vec2 b) { return std::hypot(a.x - b.x, a.y - b.y); }

// In-place lower Cholesky factor of a symmetric positive definite n × n matrix (row-major).
void cholesky(std::vector<double>& a, std::size_t n) {
    for (std::size_t j = 0; j < n; ++j) {
        double diagonal = a[j * n + j];
        for (std::size_t k = 0; k < j; ++k) diagonal -= a[j * n + k] * a[j * n + k];
        if (!(diagonal > 0.0)) throw std::runtime_error("planSurvey: the survey places' covariance is not positive definite");
        const double root = std::sqrt(diagonal);
        a[j * n + j] = root;
        for (std::size_t i = j + 1; i < n; ++i) {
            double v = a[i * n + j];
            for (std::size_t k = 0; k < j; ++k) v -= a[i * n + k] * a[j * n + k];
            a[i * n + j] = v / root;
        }
    }
}

// The posterior covariance of the map's error between `samples`, given `places` measured with
// noise variance `noise`: C = K_SS − K_SP (K_PP + noise I)⁻¹ K_PS, row-major.
std::vector<double> posteriorCovariance(const std::vector<Vec2>& samples, const std::vector<Vec2>& places, double lengthScale,
                                        double signalVariance, double noise) {
    const std::size_t n = samples.size();
    std::vector<double> c(n * n);
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = 0; j < n; ++j) c[i * n + j] = matern32(planeDistance(samples[i], samples[j]), lengthScale, signalVariance);
    const std::size_t m = places.size();
    if (m == 0) return c;
    std::vector<double> l(m * m);
    for (std::size_t i = 0; i < m; ++i)
        for (std::size_t j = 0; j < m; ++j)
            l[i * m + j] = matern32(planeDistance(places[i], places[j]), lengthScale, signalVariance) + (i == j ? noise : 0.0);
    cholesky(l, m);
    // V = L⁻¹ K_PS, column by column (a column per sample), stored sample-major.
    std::vector<double> v(n * m);
    for (std::size_t s = 0; s < n; ++s) {
        double* column = &v[s * m];
        for (std::size_t i = 0; i < m; ++i) {
            double value = matern32(planeDistance(places[i], samples[s]), lengthScale, signalVariance);
            for (std::size_t k = 0; k < i; ++k) value -= l[i * m + k] * column[k];
            column[i] = value / l[i * m + i];
        }
    }
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = i; j < n; ++j) {
            double dot = 0.0;
            for (std::size_t k = 0; k < m; ++k) dot += v[i * m + k] * v[j * m + k];
            c[i * n + j] -= dot;
            c[j * n + i] = c[i * n + j];
        }
    return c;
}

// One floor's share of the plan: its samples, their weights and the covariance as it stands.
struct FloorState {
    std::uint16_t floor = 0;
    std::uint32_t firstSample = 0;
    std::vector<Vec2> position;   // per sample
    std::vector<double> area;     // m²
    std::vector<double> heard;    // access points heard
    std::vector<double> covariance;
    std::vector<bool> excluded;   // within the spacing of a chosen place
    double floorArea = 0.0;

    std::size_t size() const { return position.size(); }
    // The expected reduction of the area-mean variance summed over heard APs by a reference at sample c.
    double value(std::size_t c, double noise) const {
        const std::size_t n = size();
        double sum = 0.0;
        for (std::size_t i = 0; i < n; ++i) {
            const double k = covariance[i * n + c];
            sum += area[i] * heard[i] * k * k;
        }
        return floorArea > 0.0 ? sum / (covariance[c * n + c] + noise) / floorArea : 0.0;
    }
    double meanVariance() const {
        const std::size_t n = size();
        double sum = 0.0;
        for (std::size_t i = 0; i < n; ++i) sum += area[i] * heard[i] * covariance[i * n + i];
        return floorArea > 0.0 ? sum / floorArea : 0.0;
    }
    // Condition on a reference taken at sample c.
    void take(std::size_t c, double noise) {
        const std::size_t n = size();
        const std::vector<double> column(covariance.begin() + static_cast<std::ptrdiff_t>(c * n),
                                         covariance.begin() + static_cast<std::ptrdiff_t>((c + 1) * n));
        const double denominator = column[c] + noise;
        for (std::size_t i = 0; i < n; ++i)
            for (std::size_t j = 0; j < n; ++j) covariance[i * n + j] -= column[i] * column[j] / denominator;
    }
};

// Access points heard at each sample: the stored prediction at all three corners of its triangle
// at least the Wi-Fi detection level.
std::vector<double> accessPointsHeardAtSamples(const rt::MapBundle& bundle, const AccuracyModel& model) {
    std::vector<double> heard(model.sampleTriangle.size(), 0.0);
    const rt::WifiPredictionView& predictions = bundle.meshPredictions();
    if (predictions.pointCount != model.vertex.size()) return heard;
    for (std::size_t s = 0; s < model.sampleTriangle.size(); ++s) {
        const auto& corners = model.corners[model.sampleTriangle[s]];
        int count = 0;
        for (std::uint32_t ap = 0; ap < predictions.accessPointCount; ++ap) {
            bool all = true;
            for (std::uint32_t v : corners) {
                const double value = predictions.at(v, ap);
                if (!(value > predictions.absentAt(v)) || value < model.options.detectionDbm) {
                    all = false;
                    break;
                }
            }
            if (all) ++count;
        }
        heard[s] = count;
    }
    return heard;
}

double pathLength(const std::vector<std::size_t>& path, const std::vector<double>& d, std::size_t n) {
    double sum = 0.0;
    for (std::size_t k = 0; k + 1 < path.size(); ++k) sum += d[path[k] * n + path[k + 1]];
    return sum;
}

// The shortest open path found: nearest neighbour from every start, each improved by 2-opt.
std::vector<std::size_t> shortestOpenPath(const std::vector<double>& d, std::size_t n) {
    std::vector<std::size_t> best;
    double bestLength = std::numeric_limits<double>::infinity();
    for (std::size_t start = 0; start < n; ++start) {
        std::vector<std::size_t> path{start};
        std::vector<bool> used(n, false);
        used[start] = true;
        while (path.size() < n) {
            std::size_t next = n;
            for (std::size_t j = 0; j < n; ++j)
                if (!used[j] && (next == n || d[path.back() * n + j] < d[path.back() * n + next])) next = j;
            used[next] = true;
            path.push_back(next);
        }
        for (bool improved = true; improved;) {
            improved = false;
            for (std::size_t i = 0; i + 1 < n; ++i)
                for (std::size_t j = i + 1; j < n; ++j) {
                    double delta = 0.0;
                    if (i > 0) delta += d[path[i - 1] * n + path[j]] - d[path[i - 1] * n + path[i]];
                    if (j + 1 < n) delta += d[path[i] * n + path[j + 1]] - d[path[j] * n + path[j + 1]];
                    if (delta < -1e-9) {
                        std::reverse(path.begin() + static_cast<std::ptrdiff_t>(i), path.begin() + static_cast<std::ptrdiff_t>(j + 1));
                        improved = true;
                    }
                }
        }
        const double length = pathLength(path, d, n);
        if (length < bestLength - 1e-9) {
            bestLength = length;
            best = path;
        }
    }
    return best;
}

rt::RouteQuery queryBetween(const SurveyPlace& a, const SurveyPlace& b) {
    rt::RouteQuery q;
    q.from = {a.position.x, a.position.y, a.floor, std::nullopt};
    q.to = {b.position.x, b.position.y, b.floor, std::nullopt};
    q.allowRestricted = true;
    return q;
}

bool onFoot(rt::RouteMove move) { return move == rt::RouteMove::Walk || move == rt::RouteMove::Door; }

// The floor changes of a routed leg, as the router's instructions find them
// (route_instructions.cpp): a run of points with one vertical move on one element; the floor
// reached is that of the point after it (a stair's own triangles carry their lower floor). A
// ramp that rises less than 0.3 m stays on its floor.
void addFloorChanges(const rt::Router& router, const SurveyLeg& leg, std::size_t legIndex, std::uint16_t startFloor,
                     std::vector<SurveyFloorChange>& out) {
    const std::vector<rt::RoutePoint>& p = leg.points;
    if (p.size() < 2) return;
    std::uint16_t floor = startFloor;
    const std::size_t last = p.size() - 1;
    for (std::size_t i = 0; i < last;) {
        if (onFoot(p[i].move)) {
            ++i;
            continue;
        }
        std::size_t j = i;
        while (j < last && p[j].move == p[i].move && p[j].element == p[i].element) ++j;
        const bool flatRamp = p[i].move == rt::RouteMove::Ramp && std::abs(p[j].z - p[i].z) < 0.3;
        if (!flatRamp && p[j].floor != floor) {
            SurveyFloorChange change;
            change.leg = legIndex;
            change.point = i;
            change.endPoint = j;
            change.fromFloor = floor;
            change.toFloor = p[j].floor;
            change.move = p[i].move;
            if (p[i].element < router.map().elements.size()) change.via = router.map().elements[p[i].element].id;
            change.from = {p[i].x, p[i].y};
            change.to = {p[j].x, p[j].y};
            out.push_back(std::move(change));
            floor = p[j].floor;
        }
        i = j;
    }
}

SurveyRoute routeThrough(const rt::MapBundle& bundle, const std::vector<SurveyPlace>& places, std::size_t floorCount) {
    SurveyRoute route;
    route.floorLengthM.assign(floorCount, 0.0);
    if (places.empty()) return route;
    const rt::Router router = rt::Router::fromBundle(bundle);
    const auto distance = [&](std::size_t a, std::size_t b) {
        const rt::RouteResult r = router.route(queryBetween(places[a], places[b]));
        return r.ok() ? r.length : kUnroutedM;
    };
    // Each floor's open path.
    std::vector<std::vector<std::size_t>> paths;
    for (std::uint16_t f = 0; f < floorCount; ++f) {
        std::vector<std::size_t> here;
        for (std::size_t i = 0; i < places.size(); ++i)
            if (places[i].floor == f) here.push_back(i);
        if (here.empty()) continue;
        const std::size_t n = here.size();
        std::vector<double> d(n * n, 0.0);
        for (std::size_t i = 0; i < n; ++i)
            for (std::size_t j = i + 1; j < n; ++j) d[i * n + j] = d[j * n + i] = distance(here[i], here[j]);
        std::vector<std::size_t> path;
        for (std::size_t k : shortestOpenPath(d, n)) path.push_back(here[k]);
        paths.push_back(std::move(path));
        route.floors.push_back(f);
    }
    // Which way to walk each floor's path: the connections between floors shortest in sum
    // (dynamic programming over the floors, two states each; 0 forwards, 1 backwards).
    const std::size_t floors = paths.size();
    const auto first = [&](std::size_t k, int way) { return way == 0 ? paths[k].front() : paths[k].back(); };
    const auto lastOf = [&](std::size_t k, int way) { return way == 0 ? paths[k].back() : paths[k].front(); };
    std::vector<std::array<double, 2>> cost(floors, {0.0, 0.0});
    std::vector<std::array<int, 2>> previous(floors, {0, 0});
    for (std::size_t k = 1; k < floors; ++k)
        for (int way = 0; way < 2; ++way) {
            double best = std::numeric_limits<double>::infinity();
            for (int before = 0; before < 2; ++before) {
                const double c = cost[k - 1][before] + distance(lastOf(k - 1, before), first(k, way));
                if (c < best - 1e-9) {
                    best = c;
                    previous[k][way] = before;
                }
            }
            cost[k][way] = best;
        }
    std::vector<int> ways(floors, 0);
    if (floors > 0) {
        ways.back() = cost.back()[1] < cost.back()[0] - 1e-9 ? 1 : 0;
        for (std::size_t k = floors - 1; k > 0; --k) ways[k - 1] = previous[k][ways[k]];
    }
    for (std::size_t k = 0; k < floors; ++k) {
        if (ways[k] == 1) std::reverse(paths[k].begin(), paths[k].end());
        route.order.insert(route.order.end(), paths[k].begin(), paths[k].end());
    }
    // The legs, as the router walks them.
    for (std::size_t k = 0; k + 1 < route.order.size(); ++k) {
        SurveyLeg leg;
        leg.from = route.order[k];
        leg.to = route.order[k + 1];
        const rt::RouteResult r = router.route(queryBetween(places[leg.from], places[leg.to]));
        leg.routed = r.ok();
        if (leg.routed) {
            leg.lengthM = r.length;
            leg.points = r.points;
            route.lengthM += r.length;
            if (places[leg.from].floor == places[leg.to].floor) route.floorLengthM[places[leg.from].floor] += r.length;
            addFloorChanges(router, leg, route.legs.size(), places[leg.from].floor, route.floorChanges);
        } else {
            route.complete = false;
        }
        route.legs.push_back(std::move(leg));
    }
    return route;
}

}  // namespace

std::string checkSurveyPlanOptions(const SurveyPlanOptions& o) {
    if (o.places > 200) return "the survey places must be at most 200";
    if (!std::isfinite(o.spacingM) || o.spacingM < 0.0 || o.spacingM > 1000.0)
        return "the survey spacing must be between 0 and 1000 m";
    if (!positiveFinite(o.lengthScaleM) || o.lengthScaleM < 0.5 || o.lengthScaleM > 100.0)
        return "the survey length scale must be between 0.5 and 100 m";
    if (!std::isfinite(o.minShareOfFirst) || o.minShareOfFirst < 0.0 || o.minShareOfFirst > 1.0)
        return "the survey places' least share of the first's reduction must be between 0 and 1";
    return {};
}

SurveyPlan planSurvey(const rt::MapBundle& bundle, const AccuracyModel& model, const SurveyPrior& prior,
                      const SurveyPlanOptions& options) {
    if (const std::string problem = checkSurveyPlanOptions(options); !problem.empty())
        throw std::invalid_argument("planSurvey: " + problem);
    SurveyPlan plan;
    plan.prior = prior;
    if (!prior.fitted) {
        plan.prior.lengthScale = options.lengthScaleM;
        plan.prior.signalVariance = model.options.modelSigmaDb * model.options.modelSigmaDb;
        plan.prior.noiseVariance = model.options.scanSigmaDb * model.options.scanSigmaDb;
    }
    const double lengthScale = plan.prior.lengthScale, signal = plan.prior.signalVariance, noise = plan.prior.noiseVariance;
    if (!positiveFinite(lengthScale) || !positiveFinite(signal) || !positiveFinite(noise))
        throw std::invalid_argument("planSurvey: the survey's length scale and variances must be above 0");

    const std::vector<double> heard = accessPointsHeardAtSamples(bundle, model);
    plan.sampleValue.assign(model.sampleTriangle.size(), 0.0);
    plan.sampleVariance.assign(model.sampleTriangle.size(), 0.0);
    std::vector<FloorState> floors;
    for (std::uint16_t f = 0; f < model.floorIds.size(); ++f) {
        FloorState state;
        state.floor = f;
        state.firstSample = model.floorSampleStart[f];
        for (std::uint32_t s = model.floorSampleStart[f]; s < model.floorSampleStart[f + 1]; ++s) {
            state.position.push_back(model.centroid[model.sampleTriangle[s]]);
            state.area.push_back(model.sampleArea[s]);
            state.heard.push_back(heard[s]);
            state.floorArea += model.sampleArea[s];
        }
        std::vector<Vec2> places;
        for (const SurveyPrior::Place& p : prior.places)
            if (p.floor == f) places.push_back(p.position);
        if (places.size() > kMaxConditioningPlaces) {
            const std::size_t stride = (places.size() + kMaxConditioningPlaces - 1) / kMaxConditioningPlaces;
            std::vector<Vec2> thinned;
            for (std::size_t i = 0; i < places.size(); i += stride) thinned.push_back(places[i]);
            places = std::move(thinned);
        }
        state.covariance = posteriorCovariance(state.position, places, lengthScale, signal, noise);
        state.excluded.assign(state.size(), false);
        SurveyFloorFigures figures;
        figures.floorId = model.floorIds[f];
        figures.varianceBeforeDb2 = state.meanVariance();
        figures.accessPointsHeard = static_cast<std::size_t>(
            state.size() == 0 ? 0.0 : *std::max_element(state.heard.begin(), state.heard.end()));
        plan.floors.push_back(figures);
        const std::size_t n = state.size();
        for (std::size_t i = 0; i < n; ++i) {
            plan.sampleValue[state.firstSample + i] = state.value(i, noise);
            plan.sampleVariance[state.firstSample + i] = state.heard[i] * state.covariance[i * n + i];
        }
        floors.push_back(std::move(state));
    }

    while (plan.places.size() < options.places) {
        std::size_t bestFloor = floors.size(), bestSample = 0;
        double bestValue = 0.0;
        for (std::size_t f = 0; f < floors.size(); ++f)
            for (std::size_t i = 0; i < floors[f].size(); ++i) {
                if (floors[f].excluded[i]) continue;
                const double v = floors[f].value(i, noise);
                if (v > bestValue) {
                    bestValue = v;
                    bestFloor = f;
                    bestSample = i;
                }
            }
        if (bestFloor == floors.size() || !(bestValue > 1e-12)) break;
        if (!plan.places.empty() && bestValue < options.minShareOfFirst * plan.places.front().reductionDb2) break;
        FloorState& state = floors[bestFloor];
        SurveyPlace place;
        place.floor = state.floor;
        place.position = state.position[bestSample];
        place.triangle = model.sampleTriangle[state.firstSample + bestSample];
        place.reductionDb2 = bestValue;
        plan.places.push_back(place);
        state.take(bestSample, noise);
        for (std::size_t i = 0; i < state.size(); ++i)
            if (planeDistance(state.position[i], place.position) < options.spacingM || i == bestSample) state.excluded[i] = true;
    }
    for (std::size_t f = 0; f < floors.size(); ++f) plan.floors[f].varianceAfterDb2 = floors[f].meanVariance();
    plan.route = routeThrough(bundle, plan.places, model.floorIds.size());
    return plan;
}

}  // namespace libfloor
