// SPDX-License-Identifier: Apache-2.0
#pragma once

// Random numbers for the particle filter. Every particle draws from its own stream, derived
// from (seed, update number, particle index) by SplitMix64, so a run gives the same particles
// whether it runs on one thread or eight and however the particles are split between threads.
// A std::mt19937_64 per particle would need 2.5 KiB of state each and a costly seeding per
// update; the filter's few global draws (resampling comb, re-seeding) do use std::mt19937_64.
// Distributions use our own mapping (Box-Muller), never the standard library's, and our own
// log, sin and cos (portable_math.hpp): the same draws on every platform.

#include <libfloor_rt/portable_math.hpp>

#include <cmath>
#include <cstdint>
#include <numbers>

namespace libfloor::rt {

inline std::uint64_t splitMix64(std::uint64_t& state) noexcept {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

class RandomStream {
public:
    RandomStream(std::uint64_t seed, std::uint64_t update, std::uint64_t particle) noexcept {
        std::uint64_t s = seed;
        m_state = splitMix64(s) ^ (update * 0xD1B54A32D192ED03ull);
        m_state = splitMix64(m_state) ^ (particle * 0x8CB92BA72F3D8DD7ull);
    }

    std::uint64_t next() noexcept { return splitMix64(m_state); }
    double uniform() noexcept { return static_cast<double>(next() >> 11) * (1.0 / 9007199254740992.0); }  // [0, 1)
    // Box-Muller gives two independent normals per pair of uniforms: the second is kept.
    double normal() noexcept {
        if (m_hasSpare) {
            m_hasSpare = false;
            return m_spare;
        }
        const double u1 = 1.0 - uniform();  // (0, 1]: log is finite
        const double u2 = uniform();
        const double r = std::sqrt(-2.0 * portable::log(u1));
        double sine = 0.0, cosine = 0.0;
        portable::sincos(2.0 * std::numbers::pi * u2, sine, cosine);
        m_spare = r * sine;
        m_hasSpare = true;
        return r * cosine;
    }

private:
    std::uint64_t m_state = 0;
    double m_spare = 0.0;
    bool m_hasSpare = false;
};

// [0, 1) from a std::mt19937_64-like engine, our own mapping.
template <typename Engine>
double uniformFrom(Engine& engine) noexcept {
    return static_cast<double>(engine() >> 11) * (1.0 / 9007199254740992.0);
}

}  // namespace libfloor::rt
