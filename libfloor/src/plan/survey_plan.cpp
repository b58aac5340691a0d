// SPDX-License-Identifier: GPL-3.0-or-later
#include <libfloor/plan/survey_plan.hpp>

#include <libfloor_rt/routing/router.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace libfloor {

namespace {

constexpr double kFloorChangePenaltyM = 1000.0;  // nearest-first ordering finishes a floor before the next

double matern32(double distance, double lengthScale) {
    const double r = std::sqrt(3.0) * distance / lengthScale;
    return (1.0 + r) * std::exp(-r);
}

// Per floor, the covariance of the map's error between that floor's samples (row-major).
struct FloorCovariance {
    std::uint32_t first = 0;
    std::uint32_t count = 0;
    std::vector<double> c;
};

}  // namespace

std::string checkSurveyPlanOptions(const SurveyPlanOptions& o) {
    if (o.spots < 1 || o.spots > 1000) return "the survey spots must be between 1 and 1000";
    if (!std::isfinite(o.lengthScaleM) || o.lengthScaleM < 0.5 || o.lengthScaleM > 200.0)
        return "the survey length scale must be between 0.5 and 200 m";
    if (!std::isfinite(o.measurementSigmaDb) || o.measurementSigmaDb < 0.1 || o.measurementSigmaDb > 50.0)
        return "the survey measurement sigma must be between 0.1 and 50 dB";
    return {};
}

SurveyPlan planSurvey(const rt::MapBundle& bundle, const AccuracyModel& model, const SurveyPlanOptions& options) {
    SurveyPlan plan;
    const rt::WifiPredictionView& predictions = bundle.meshPredictions();
    const bool storedSigma = !predictions.sigma.empty() && predictions.pointCount == model.vertex.size();
    const double modelVariance = model.options.modelSigmaDb * model.options.modelSigmaDb;
    const std::size_t samples = model.sampleTriangle.size();
    std::vector<double> sd(samples);
    for (std::size_t s = 0; s < samples; ++s) {
        double variance = 0.0;
        for (std::uint32_t v : model.corners[model.sampleTriangle[s]]) {
            const double sigma = storedSigma ? predictions.sigmaAt(v) : 0.0;
            variance += (storedSigma ? sigma * sigma : modelVariance) / 3.0;
        }
        sd[s] = std::sqrt(variance);
    }
    std::vector<FloorCovariance> floors;
    for (std::size_t f = 0; f + 1 < model.floorSampleStart.size(); ++f) {
        FloorCovariance fc;
        fc.first = model.floorSampleStart[f];
        fc.count = model.floorSampleStart[f + 1] - fc.first;
        fc.c.resize(static_cast<std::size_t>(fc.count) * fc.count);
        for (std::uint32_t i = 0; i < fc.count; ++i)
            for (std::uint32_t j = 0; j < fc.count; ++j) {
                const Vec2 a = model.centroid[model.sampleTriangle[fc.first + i]];
                const Vec2 b = model.centroid[model.sampleTriangle[fc.first + j]];
                fc.c[i * fc.count + j] =
                    sd[fc.first + i] * sd[fc.first + j] * matern32(std::hypot(a.x - b.x, a.y - b.y), options.lengthScaleM);
            }
        floors.push_back(std::move(fc));
    }
    const double noise = options.measurementSigmaDb * options.measurementSigmaDb;
    const auto gainOf = [&](const FloorCovariance& fc, std::uint32_t u) {
        double sum = 0.0;
        for (std::uint32_t s = 0; s < fc.count; ++s) {
            const double c = fc.c[s * fc.count + u];
            sum += model.sampleArea[fc.first + s] * c * c;
        }
        return sum / (fc.c[u * fc.count + u] + noise);
    };
    std::vector<double> sampleGain(samples, 0.0);
    for (const FloorCovariance& fc : floors)
        for (std::uint32_t u = 0; u < fc.count; ++u) sampleGain[fc.first + u] = gainOf(fc, u);
    plan.gain.resize(model.centroid.size());
    for (std::size_t t = 0; t < model.centroid.size(); ++t) plan.gain[t] = sampleGain[model.sampleOf[t]];

    std::vector<SurveySpot> chosen;
    for (int k = 0; k < options.spots; ++k) {
        double best = 0.0;
        std::size_t bestFloor = 0;
        std::uint32_t bestSample = 0;
        bool found = false;
        for (std::size_t f = 0; f < floors.size(); ++f)
            for (std::uint32_t u = 0; u < floors[f].count; ++u) {
                const double g = gainOf(floors[f], u);
                if (g > best * (1.0 + 1e-12) && g > 1e-9) {
                    best = g;
                    bestFloor = f;
                    bestSample = u;
                    found = true;
                }
            }
        if (!found) break;
        FloorCovariance& fc = floors[bestFloor];
        const Vec2 at = model.centroid[model.sampleTriangle[fc.first + bestSample]];
        chosen.push_back({static_cast<std::uint16_t>(bestFloor), at, best});
        // Condition on a reading at the spot: C ← C − c cᵀ with c = C(·, u) / sqrt(C(u, u) + σ_m²).
        std::vector<double> c(fc.count);
        const double scale = 1.0 / std::sqrt(fc.c[bestSample * fc.count + bestSample] + noise);
        for (std::uint32_t s = 0; s < fc.count; ++s) c[s] = fc.c[s * fc.count + bestSample] * scale;
        for (std::uint32_t i = 0; i < fc.count; ++i)
            for (std::uint32_t j = 0; j < fc.count; ++j) fc.c[i * fc.count + j] -= c[i] * c[j];
    }
    if (chosen.empty()) return plan;

    // Visit nearest-first from the most valuable spot.
    std::vector<bool> visited(chosen.size(), false);
    std::size_t current = 0;
    visited[0] = true;
    plan.spots.push_back(chosen[0]);
    for (std::size_t n = 1; n < chosen.size(); ++n) {
        double nearest = std::numeric_limits<double>::infinity();
        std::size_t next = 0;
        for (std::size_t i = 0; i < chosen.size(); ++i) {
            if (visited[i]) continue;
            const double d = std::hypot(chosen[i].position.x - chosen[current].position.x,
                                        chosen[i].position.y - chosen[current].position.y) +
                             kFloorChangePenaltyM * std::abs(static_cast<int>(chosen[i].floor) - static_cast<int>(chosen[current].floor));
            if (d < nearest) {
                nearest = d;
                next = i;
            }
        }
        visited[next] = true;
        current = next;
        plan.spots.push_back(chosen[next]);
    }
    const rt::Router router = rt::Router::fromBundle(bundle);
    plan.route.push_back({plan.spots[0].floor, plan.spots[0].position.x, plan.spots[0].position.y, 0});
    std::size_t from = 0;
    for (std::size_t i = 1; i < plan.spots.size(); ++i) {
        rt::RouteQuery query;
        query.from = {plan.spots[from].position.x, plan.spots[from].position.y, plan.spots[from].floor, std::nullopt};
        query.to = {plan.spots[i].position.x, plan.spots[i].position.y, plan.spots[i].floor, std::nullopt};
        const rt::RouteResult result = router.route(query);
        if (!result.ok()) {
            plan.unreachable.push_back(model.floorIds[plan.spots[i].floor] + " " + std::to_string(plan.spots[i].position.x) + " " +
                                       std::to_string(plan.spots[i].position.y) + ": " + result.message);
            continue;
        }
        for (std::size_t p = 1; p < result.points.size(); ++p)
            plan.route.push_back({result.points[p].floor, result.points[p].x, result.points[p].y, -1});
        plan.route.back().spot = static_cast<int>(i);
        plan.routeLengthM += result.length;
        from = i;
    }
    return plan;
}

}  // namespace libfloor
