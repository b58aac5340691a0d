// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/sensors/biquad.hpp>

#include <libfloor_rt/portable_math.hpp>

#include <cmath>
#include <numbers>

namespace libfloor::rt {

namespace {

struct Prewarped {
    double cosW = 1.0;
    double alpha = 0.0;
};

Prewarped prewarp(double sampleRateHz, double frequencyHz, double q) noexcept {
    const double w0 = 2.0 * std::numbers::pi * frequencyHz / sampleRateHz;
    return {portable::cos(w0), portable::sin(w0) / (2.0 * q)};
}

BiquadCoefficients normalize(double b0, double b1, double b2, double a0, double a1, double a2) noexcept {
    return {b0 / a0, b1 / a0, b2 / a0, a1 / a0, a2 / a0};
}

}  // namespace

BiquadCoefficients designLowPass(double sampleRateHz, double cutoffHz, double q) noexcept {
    const auto [c, alpha] = prewarp(sampleRateHz, cutoffHz, q);
    return normalize((1.0 - c) / 2.0, 1.0 - c, (1.0 - c) / 2.0, 1.0 + alpha, -2.0 * c, 1.0 - alpha);
}

BiquadCoefficients designHighPass(double sampleRateHz, double cutoffHz, double q) noexcept {
    const auto [c, alpha] = prewarp(sampleRateHz, cutoffHz, q);
    return normalize((1.0 + c) / 2.0, -(1.0 + c), (1.0 + c) / 2.0, 1.0 + alpha, -2.0 * c, 1.0 - alpha);
}

BiquadCoefficients designBandPass(double sampleRateHz, double centreHz, double q) noexcept {
    const auto [c, alpha] = prewarp(sampleRateHz, centreHz, q);
    return normalize(alpha, 0.0, -alpha, 1.0 + alpha, -2.0 * c, 1.0 - alpha);
}

double dcGain(const BiquadCoefficients& c) noexcept {
    const double den = 1.0 + c.a1 + c.a2;
    return den == 0.0 ? 0.0 : (c.b0 + c.b1 + c.b2) / den;
}

void Biquad::settleTo(double x) noexcept {
    const double y = dcGain(m_c) * x;
    m_x1 = m_x2 = x;
    m_y1 = m_y2 = y;
}

}  // namespace libfloor::rt
