// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Train/test splits of reference samples by their source (a static reference or a walk), so
// that no place contributes to both sides. Deterministic: a given seed gives the same split.

#include <libfloor/model/building.hpp>
#include <libfloor/model/references.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace libfloor {

struct ReferenceSplit {
    std::vector<ReferenceSample> training;
    std::vector<ReferenceSample> test;
    std::vector<std::string> testSources;  // sorted
};

// round(testFraction · sources) distinct source ids, drawn with a seeded shuffle of the sorted
// ids, go to the test side (testFraction is clamped to [0, 1]).
ReferenceSplit splitBySource(const std::vector<ReferenceSample>& samples, double testFraction, std::uint64_t seed);

// Real survey data: every second walk in the building's order is held out (half the walks
// each side); static references always train.
ReferenceSplit splitByWalk(const Building& building, const std::vector<ReferenceSample>& samples);

}  // namespace libfloor
