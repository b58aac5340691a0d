// SPDX-License-Identifier: GPL-3.0-or-later
#include <libfloor/wifi/reference_split.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

namespace libfloor {
namespace {

ReferenceSplit partition(const std::vector<ReferenceSample>& samples, const std::set<std::string>& test) {
    ReferenceSplit split;
    for (const ReferenceSample& s : samples) (test.contains(s.sourceId) ? split.test : split.training).push_back(s);
    split.testSources.assign(test.begin(), test.end());
    return split;
}

}  // namespace

ReferenceSplit splitBySource(const std::vector<ReferenceSample>& samples, double testFraction, std::uint64_t seed) {
    std::set<std::string> unique;
    for (const ReferenceSample& s : samples) unique.insert(s.sourceId);
    std::vector<std::string> sources(unique.begin(), unique.end());
    // Fisher–Yates with our own mapping from the 64-bit engine to an index (std distributions
    // differ between standard libraries). The modulo bias is below 2^-40 for any realistic count.
    std::mt19937_64 rng(seed);
    for (std::size_t i = sources.size(); i > 1; --i) {
        const std::size_t j = static_cast<std::size_t>(rng() % i);
        std::swap(sources[i - 1], sources[j]);
    }
    const double fraction = std::clamp(std::isfinite(testFraction) ? testFraction : 0.0, 0.0, 1.0);
    const auto count = static_cast<std::size_t>(std::llround(fraction * static_cast<double>(sources.size())));
    return partition(samples, std::set<std::string>(sources.begin(), sources.begin() + static_cast<long>(count)));
}

ReferenceSplit splitByWalk(const Building& building, const std::vector<ReferenceSample>& samples) {
    std::set<std::string> test;
    for (std::size_t i = 1; i < building.walks.size(); i += 2) test.insert(building.walks[i].id);
    return partition(samples, test);
}

}  // namespace libfloor
