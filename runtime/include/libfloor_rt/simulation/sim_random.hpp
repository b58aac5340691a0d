// SPDX-License-Identifier: Apache-2.0
#pragma once

// The walk simulator's random numbers: a seeded std::mt19937_64 with our own mapping to uniform
// and normal numbers (the standard distributions differ between library implementations, and
// the simulator's output must be byte-identical everywhere for a seed). Every sensor draws from
// its own stream, derived from the walk's seed and a stream name, so that changing one sensor's
// options does not change what the others produce.

#include <libfloor_rt/portable_math.hpp>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <string_view>

namespace libfloor::rt {

class SimRandom {
public:
    explicit SimRandom(std::uint64_t seed) : m_rng(seed) {}
    SimRandom(std::uint64_t seed, std::string_view stream) : m_rng(mix(seed, stream)) {}

    double uniform() { return static_cast<double>(m_rng() >> 11) * (1.0 / 9007199254740992.0); }  // [0, 1)
    double uniform(double a, double b) { return a + (b - a) * uniform(); }
    double normal() {  // Box-Muller, one value per call (no cached pair: simpler to reason about)
        const double u1 = 1.0 - uniform();
        const double u2 = uniform();
        return std::sqrt(-2.0 * portable::log(u1)) * portable::cos(2.0 * std::numbers::pi * u2);
    }
    double normal(double mean, double sigma) { return mean + sigma * normal(); }
    bool chance(double probability) { return uniform() < probability; }
    // An index in [0, n), n > 0.
    std::size_t index(std::size_t n) { return static_cast<std::size_t>(uniform() * static_cast<double>(n)) % n; }

private:
    // FNV-1a of the stream name folded into the seed through one splitmix64 round.
    static std::uint64_t mix(std::uint64_t seed, std::string_view stream) {
        std::uint64_t h = 14695981039346656037ull;
        for (char c : stream) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
        std::uint64_t z = seed ^ h;
        z += 0x9e3779b97f4a7c15ull;
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
        return z ^ (z >> 31);
    }

    std::mt19937_64 m_rng;
};

}  // namespace libfloor::rt
