// SPDX-License-Identifier: Apache-2.0
#pragma once

// Second-order IIR sections (biquads) in direct form 1, thesis (2.25):
//   y[n] = (b0 x[n] + b1 x[n-1] + b2 x[n-2] - a1 y[n-1] - a2 y[n-2]) / a0
// and their design from a cut-off frequency and Q by the bilinear transform (the usual
// "audio EQ cookbook" formulas). With Q = 1/sqrt(2) at fs = 100 Hz they give the values of
// thesis table A.1 (see tests/runtime/sensors/test_sensor_biquad.cpp).

namespace libfloor::rt {

// Normalized so that a0 = 1.
struct BiquadCoefficients {
    double b0 = 1.0;
    double b1 = 0.0;
    double b2 = 0.0;
    double a1 = 0.0;
    double a2 = 0.0;
};

inline constexpr double kButterworthQ = 0.70710678118654752;

BiquadCoefficients designLowPass(double sampleRateHz, double cutoffHz, double q = kButterworthQ) noexcept;
BiquadCoefficients designHighPass(double sampleRateHz, double cutoffHz, double q = kButterworthQ) noexcept;
// Band-pass with 0 dB gain at the centre frequency.
BiquadCoefficients designBandPass(double sampleRateHz, double centreHz, double q) noexcept;

// The filter's gain at DC (z = 1): what a constant input settles to.
double dcGain(const BiquadCoefficients& c) noexcept;

class Biquad {
public:
    explicit Biquad(const BiquadCoefficients& c = {}) noexcept : m_c(c) {}

    double process(double x) noexcept {
        const double y = m_c.b0 * x + m_c.b1 * m_x1 + m_c.b2 * m_x2 - m_c.a1 * m_y1 - m_c.a2 * m_y2;
        m_x2 = m_x1;
        m_x1 = x;
        m_y2 = m_y1;
        m_y1 = y;
        return y;
    }

    // Puts the filter in the steady state of a constant input, so that a stream that starts at,
    // say, 9.81 m/s² causes no start-up transient (the thesis pre-feeds 9.81 for this).
    void settleTo(double x) noexcept;

    const BiquadCoefficients& coefficients() const noexcept { return m_c; }

private:
    BiquadCoefficients m_c;
    double m_x1 = 0.0;
    double m_x2 = 0.0;
    double m_y1 = 0.0;
    double m_y2 = 0.0;
};

}  // namespace libfloor::rt
