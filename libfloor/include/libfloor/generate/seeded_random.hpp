// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// A seeded random source whose numbers are the same with every standard library: the
// std::*_distribution classes are implementation-defined, so the mappings are written out here.

#include <cstdint>
#include <random>

namespace libfloor {

class SeededRandom {
public:
    explicit SeededRandom(std::uint64_t seed) : m_engine(seed) {}

    // Uniform in [0, 1): the top 53 bits of one 64-bit draw.
    double uniform01();
    // Uniform in [low, high).
    double uniform(double low, double high);
    // Uniform integer in [0, count); count must be positive.
    std::uint64_t index(std::uint64_t count);
    // True with the given probability.
    bool chance(double probability);
    // Standard normal N(0, 1) by the Box-Muller transform; the second value of a pair is kept.
    double gaussian();
    std::uint64_t raw() { return m_engine(); }

private:
    std::mt19937_64 m_engine;
    bool m_hasSpare = false;
    double m_spare = 0.0;
};

}  // namespace libfloor
