// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// What a walk-through survey must cover: where reference measurements would most reduce the
// radio map's variance, and a route through those places that a surveyor can follow.
//
// The radio map's error is modelled as a Gaussian process over each floor, with the variance
// the bundle gives each place (the survey correction's σ², or the model σ² where there is none)
// and a Matérn 3/2 correlation of length `lengthScaleM` between places of one floor (none across
// floors): C(s, u) = σ_s σ_u k(|s − u|). On the accuracy model's ambiguity samples:
//   gain(u) = Σ_s area_s · C(s, u)² / (C(u, u) + σ_m²)
// is the area-weighted variance (dB² m²) one reference at u (reading noise σ_m) takes away. The
// spots are chosen greedily, each the largest gain after conditioning on the ones before it
// (rank-one updates of C), and visited in nearest-first order from the first, along the
// runtime router's routes (default profile). Deterministic.

#include <libfloor/plan/accuracy_map.hpp>

#include <libfloor_rt/map_bundle.hpp>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace libfloor {

struct SurveyPlanOptions {
    int spots = 10;
    double lengthScaleM = 8.0;
    double measurementSigmaDb = 4.0;  // one reference's reading noise (a few scans averaged)
};

// Empty when usable, else which option is wrong and why.
std::string checkSurveyPlanOptions(const SurveyPlanOptions& options);

struct SurveySpot {
    std::uint16_t floor = 0;
    Vec2 position;
    double gain = 0.0;  // dB² m², when it was chosen
};

struct SurveyRoutePoint {
    std::uint16_t floor = 0;
    double x = 0.0, y = 0.0;
    int spot = -1;  // index into spots where the route reaches one, else -1
};

struct SurveyPlan {
    std::vector<double> gain;          // per mesh triangle (its sample's), before any spot
    std::vector<SurveySpot> spots;     // in the order visited
    std::vector<SurveyRoutePoint> route;
    double routeLengthM = 0.0;
    std::vector<std::string> unreachable;  // spots the router could not reach, as "floor x y: why"
};

SurveyPlan planSurvey(const rt::MapBundle& bundle, const AccuracyModel& model, const SurveyPlanOptions& options);

}  // namespace libfloor
