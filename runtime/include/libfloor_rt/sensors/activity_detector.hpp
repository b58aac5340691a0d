// SPDX-License-Identifier: Apache-2.0
#pragma once

// Activity detection (thesis 2.6): standing, walking, stairs up, stairs down, from two features
// over a 500 ms window, recomputed at every barometer reading:
//   f_σ (2.77): the standard deviation of the accelerometer magnitude (m/s², compensated sums,
//               which the thesis found necessary to keep E(X²) − E(X)² from going negative);
//   f_Δ (2.78): the pressure change over the window (hPa; pressure falls going up).
// Two classifiers as in the thesis: naive Bayes with one axis-aligned 2-D Gaussian per class
// (table 6.11, arg max (2.82); the default, 95-99.6 % in table 6.10) and the decision tree of
// fig. 2.17 (τ_accel = 0.61, τ_baro = 0.0065 hPa per 500 ms). Without a barometer only
// standing and walking can be told apart.

#include <libfloor_rt/sensors/fixed_rate_resampler.hpp>
#include <libfloor_rt/sensors/vector3.hpp>

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>
#include <vector>

namespace libfloor::rt {

enum class Activity { Standing, Walking, StairsUp, StairsDown };
std::string_view toString(Activity activity) noexcept;

enum class ActivityClassifier { NaiveBayes, DecisionTree };

struct ActivityFeatures {
    double accelStdDev = 0.0;                // f_σ, m/s²
    std::optional<double> pressureDeltaHpa;  // f_Δ, hPa over the window; none without a barometer
};

struct ActivityClassGaussian {  // per class: mean and σ of each feature
    double accelMean, accelSigma, pressureMean, pressureSigma;
};

struct ActivityConfig {
    double windowS = 0.5;
    double accelRateHz = 100.0;
    ActivityClassifier classifier = ActivityClassifier::NaiveBayes;
    double tauAccel = 0.61;
    double tauBaro = 0.0065;  // hPa per window
    // Table 6.11 (500 ms window), order Standing, Walking, StairsUp, StairsDown.
    std::array<ActivityClassGaussian, 4> classes{{
        {0.28, 0.12, -0.10e-2, 1.86e-3},
        {1.60, 0.39, -0.08e-2, 2.54e-3},
        {1.29, 0.60, -1.51e-2, 6.16e-3},
        {1.67, 0.48, +1.62e-2, 4.23e-3},
    }};
};

struct ActivityEstimate {
    double tS = 0.0;
    Activity activity = Activity::Standing;
    ActivityFeatures features;
    std::array<double, 4> likelihood{};  // p(c | Ω) per class (naive Bayes); 0/1 for the tree
};

// Classifies one feature pair.
ActivityEstimate classifyActivity(const ActivityFeatures& features, const ActivityConfig& config) noexcept;

class ActivityDetector {
public:
    explicit ActivityDetector(ActivityConfig config = {});

    void pushAccelerometer(double tS, const Vector3& a) noexcept;
    // Classifies at every barometer reading once both windows are full.
    std::optional<ActivityEstimate> pushPressure(double tS, double hPa) noexcept;
    // For phones without a barometer: classifies from the accelerometer alone.
    std::optional<ActivityEstimate> classifyNow(double tS) const noexcept;

    std::optional<double> accelStdDev() const noexcept;

private:
    struct Compensated {  // Kahan summation
        double sum = 0.0;
        double c = 0.0;
        void add(double x) noexcept {
            const double y = x - c;
            const double t = sum + y;
            c = (t - sum) - y;
            sum = t;
        }
    };
    struct PressureSample {
        double tS;
        double hPa;
    };

    void pushMagnitude(double magnitude) noexcept;

    ActivityConfig m_config;
    FixedRateResampler<double> m_resampler;
    std::vector<double> m_magnitudes;  // ring, one window
    std::size_t m_next = 0;
    std::size_t m_filled = 0;
    Compensated m_sum;
    Compensated m_sumSq;
    std::vector<PressureSample> m_pressures;  // ring
    std::size_t m_pressureHead = 0;           // index of the newest
    std::size_t m_pressureCount = 0;
};

}  // namespace libfloor::rt
