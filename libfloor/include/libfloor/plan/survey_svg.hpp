// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// A picture of one floor's survey plan (libfloor/plan/survey_plan.hpp): every navigation-mesh
// triangle filled by the value of one reference measurement at its ambiguity sample (white:
// nothing to gain, through yellow and orange to dark red at the floor's largest value), the
// bundle's walls, the survey places so far (grey dots), the chosen places (magenta, numbered in
// the order chosen), the route's stretches on the floor (blue; a stair's on its lower floor),
// orange diamonds labelled with the floor and element where the route leaves the floor or
// arrives on it, a legend in dB² and the floor's figures.
// Deterministic text (fixed number format).

#include <libfloor/plan/accuracy_map.hpp>
#include <libfloor/plan/survey_plan.hpp>

#include <libfloor_rt/map_bundle.hpp>

#include <cstdint>
#include <string>

namespace libfloor {

struct SurveySvgOptions {
    double pixelsPerMetre = 8.0;
};

// Empty string for a floor the bundle does not have.
std::string surveySvg(const rt::MapBundle& bundle, const AccuracyModel& model, const SurveyPlan& plan, std::uint16_t floor,
                      const SurveySvgOptions& options = {});

}  // namespace libfloor
