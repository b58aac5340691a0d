// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// What a walk-through survey must cover (docs/planning.md): where one more reference
// measurement would most reduce the radio map's variance, the places a surveyor should measure,
// and a route through them.
//
//   prior     The survey correction's Gaussian process (libfloor/wifi/residual_kriging.hpp):
//             Matérn 3/2 in the plane with ℓ, σ_f², σ_n² as the build fitted them, else the
//             options' (ℓ = `lengthScaleM`, σ_f = the accuracy map's model σ, σ_n = its scan σ);
//             floors independent. Conditioned on the survey places the build used (static
//             references, walk scans), it gives the posterior covariance C of the map's error
//             between the accuracy model's ambiguity samples (one triangle per 2 m cell).
//   value     A reference at sample c (σ_n² of noise) lowers the variance at x by
//             C(x, c)² / (C(c, c) + σ_n²), for every access point heard at x (its stored
//             prediction at the sample's three vertices at least the Wi-Fi detection level).
//             Summed over access points and over the floor's samples weighted by their area, and
//             divided by the floor's area: the expected reduction, in dB², of the floor's
//             area-mean variance summed over access points.
//   places    Greedy: the sample of largest value on any floor that is at least `spacingM` from
//             the places chosen on its floor; C is then conditioned on it (the reference taken)
//             and the values recomputed; `places` times, or fewer when no sample is left or the
//             next would remove less than `minShareOfFirst` of what the first removes.
//   route     One route through every place, floor by floor: per floor an open path through
//             that floor's places (router distances between every pair: the runtime router on
//             the bundle, default profile, restricted areas allowed, a surveyor is staff; a
//             nearest-neighbour tour from every place, each improved by 2-opt, the shortest kept,
//             ties: the lowest start); the floors in ascending order, each path walked forwards
//             or backwards so that the router's connections between one floor's last place and
//             the next floor's first (through the building's stairs, escalators, ramps or
//             elevators) are shortest in sum (ties: forwards). The route is the router's legs in
//             that order, its length their sum; where a leg rides or climbs to another floor is
//             a floor change.
//
// Deterministic: the same bundle, survey and options give the same numbers.

#include <libfloor/model/vec.hpp>
#include <libfloor/plan/accuracy_map.hpp>

#include <libfloor_rt/map_bundle.hpp>
#include <libfloor_rt/routing/router.hpp>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace libfloor {

struct SurveyPlanOptions {
    std::size_t places = 8;       // survey places to choose over the building
    double spacingM = 6.0;        // at least this far apart on a floor
    double lengthScaleM = 5.0;    // ℓ when the build fitted no survey correction
    // The choice stops when the next place would remove less than this share of what the first removes.
    double minShareOfFirst = 0.1;
};

// Empty when usable, else which option is wrong and why.
std::string checkSurveyPlanOptions(const SurveyPlanOptions& options);

// The survey so far: what MapBuildResult::survey holds.
struct SurveyPrior {
    struct Place {
        std::uint16_t floor = 0;
        Vec2 position;
    };
    std::vector<Place> places;
    bool fitted = false;          // the hyperparameters below come from the build's correction
    double lengthScale = 0.0;     // metres
    double signalVariance = 0.0;  // dB²
    double noiseVariance = 0.0;   // dB²
};

struct SurveyPlace {
    std::uint16_t floor = 0;
    Vec2 position;                // the sample triangle's centroid
    std::uint32_t triangle = 0;   // mesh triangle
    double reductionDb2 = 0.0;    // expected reduction of the floor's area-mean variance (summed over APs) when taken
};

struct SurveyLeg {
    std::size_t from = 0, to = 0;      // indices into SurveyPlan::places
    bool routed = false;               // the router found a way
    double lengthM = 0.0;              // the router's length (0 when not routed)
    std::vector<rt::RoutePoint> points;  // the router's points, with their floor and move (empty when not routed)
};

// Where the route leaves one floor for another: a stretch of stairs, escalator, ramp or an
// elevator ride on one element, from points[point] to points[endPoint] of the leg.
struct SurveyFloorChange {
    std::size_t leg = 0;               // index into SurveyRoute::legs
    std::size_t point = 0, endPoint = 0;
    std::uint16_t fromFloor = 0, toFloor = 0;
    rt::RouteMove move = rt::RouteMove::Stairs;
    std::string via;                   // the element's id (the stairs, the elevator)
    Vec2 from, to;                     // where it leaves fromFloor and arrives on toFloor
};

struct SurveyRoute {
    std::vector<std::uint16_t> floors;   // the floors with places, in the order walked (ascending)
    std::vector<std::size_t> order;      // every place in walking order (indices into SurveyPlan::places)
    std::vector<SurveyLeg> legs;         // order.size() − 1 of them
    std::vector<SurveyFloorChange> floorChanges;  // in walking order
    std::vector<double> floorLengthM;    // per floor: the routed legs between two of its places
    double lengthM = 0.0;                // sum of the routed legs
    bool complete = true;                // every leg routed
};

struct SurveyFloorFigures {
    std::string floorId;
    double varianceBeforeDb2 = 0.0;  // area-mean over the floor's samples of the variance summed over heard APs
    double varianceAfterDb2 = 0.0;   // the same with the chosen places taken
    std::size_t accessPointsHeard = 0;  // the most heard at one sample of the floor
};

struct SurveyPlan {
    SurveyPrior prior;                   // with the hyperparameters used
    std::vector<double> sampleValue;     // per ambiguity sample: the value of one reference there, before any choice (dB²)
    std::vector<double> sampleVariance;  // per sample: the map's variance summed over heard APs, before (dB²)
    std::vector<SurveyPlace> places;     // in the order chosen
    SurveyRoute route;                   // through every place (empty without places)
    std::vector<SurveyFloorFigures> floors;
};

// `options` must pass checkSurveyPlanOptions (std::invalid_argument otherwise); `model` must be
// prepareAccuracyModel of `bundle`.
SurveyPlan planSurvey(const rt::MapBundle& bundle, const AccuracyModel& model, const SurveyPrior& prior,
                      const SurveyPlanOptions& options = {});

}  // namespace libfloor
