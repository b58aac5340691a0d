// SPDX-License-Identifier: Apache-2.0
#pragma once

// Deterministic synthetic sensor signals for the sensor tests: std::mt19937_64 with our own
// mapping to uniform and normal numbers (std distributions differ between standard libraries).

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

namespace libfloor::rt::test {

class Noise {
public:
    explicit Noise(std::uint64_t seed) : m_rng(seed) {}
    double uniform() { return static_cast<double>(m_rng() >> 11) * (1.0 / 9007199254740992.0); }  // [0, 1)
    double uniform(double a, double b) { return a + (b - a) * uniform(); }
    double normal() {  // Box-Muller
        const double u1 = 1.0 - uniform();
        const double u2 = uniform();
        return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
    }

private:
    std::mt19937_64 m_rng;
};

}  // namespace libfloor::rt::test
