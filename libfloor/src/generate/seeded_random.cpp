// SPDX-License-Identifier: GPL-3.0-or-later
#include <libfloor/generate/seeded_random.hpp>

#include <cmath>
#include <numbers>

namespace libfloor {

double SeededRandom::uniform01() {
    return static_cast<double>(m_engine() >> 11) * 0x1.0p-53;
}

double SeededRandom::uniform(double low, double high) {
    return low + (high - low) * uniform01();
}

std::uint64_t SeededRandom::index(std::uint64_t count) {
    // Rejection keeps the result unbiased for counts that do not divide 2^64.
    const std::uint64_t limit = count == 0 ? 0 : (~std::uint64_t{0} / count) * count;
    for (;;) {
        const std::uint64_t draw = m_engine();
        if (count == 0) return 0;
        if (draw < limit) return draw % count;
    }
}

bool SeededRandom::chance(double probability) {
    return uniform01() < probability;
}

double SeededRandom::gaussian() {
    if (m_hasSpare) {
        m_hasSpare = false;
        return m_spare;
    }
    // 1 - u lies in (0, 1], so the logarithm stays finite.
    const double u1 = 1.0 - uniform01();
    const double u2 = uniform01();
    const double radius = std::sqrt(-2.0 * std::log(u1));
    const double angle = 2.0 * std::numbers::pi * u2;
    m_spare = radius * std::sin(angle);
    m_hasSpare = true;
    return radius * std::cos(angle);
}

}  // namespace libfloor
