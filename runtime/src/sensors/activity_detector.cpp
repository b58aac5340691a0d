// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/sensors/activity_detector.hpp>

#include <libfloor_rt/portable_math.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace libfloor::rt {

std::string_view toString(Activity activity) noexcept {
    switch (activity) {
    case Activity::Standing: return "standing";
    case Activity::Walking: return "walking";
    case Activity::StairsUp: return "stairs-up";
    case Activity::StairsDown: return "stairs-down";
    }
    return "unknown";
}

namespace {

constexpr double kGravityShift = 9.80665;      // magnitudes are summed relative to this (precision)
constexpr std::size_t kPressureCapacity = 256;  // > 0.5 s at any barometer rate phones have

double normalDensity(double x, double mean, double sigma) noexcept {
    const double z = (x - mean) / sigma;
    return portable::exp(-0.5 * z * z) / (sigma * std::sqrt(2.0 * std::numbers::pi));
}

}  // namespace

ActivityEstimate classifyActivity(const ActivityFeatures& f, const ActivityConfig& config) noexcept {
    ActivityEstimate e;
    e.features = f;
    if (config.classifier == ActivityClassifier::DecisionTree) {
        // Fig. 2.17: still → standing; moving without pressure change → walking; else stairs.
        if (f.accelStdDev < config.tauAccel) {
            e.activity = Activity::Standing;
        } else if (!f.pressureDeltaHpa || std::abs(*f.pressureDeltaHpa) < config.tauBaro) {
            e.activity = Activity::Walking;
        } else {
            e.activity = *f.pressureDeltaHpa < 0.0 ? Activity::StairsUp : Activity::StairsDown;
        }
        e.likelihood[static_cast<std::size_t>(e.activity)] = 1.0;
        return e;
    }
    const std::size_t classes = f.pressureDeltaHpa ? 4 : 2;
    std::size_t best = 0;
    for (std::size_t i = 0; i < classes; ++i) {
        const ActivityClassGaussian& g = config.classes[i];
        double p = normalDensity(f.accelStdDev, g.accelMean, g.accelSigma);
        if (f.pressureDeltaHpa) p *= normalDensity(*f.pressureDeltaHpa, g.pressureMean, g.pressureSigma);
        e.likelihood[i] = p;
        if (p > e.likelihood[best]) best = i;
    }
    e.activity = static_cast<Activity>(best);
    return e;
}

ActivityDetector::ActivityDetector(ActivityConfig config)
    : m_config(config),
      m_resampler(ResamplerConfig{config.accelRateHz, 0.25}),
      m_magnitudes(std::max<std::size_t>(2, static_cast<std::size_t>(std::lround(config.windowS * config.accelRateHz))), 0.0),
      m_pressures(kPressureCapacity, PressureSample{0.0, 0.0}) {}

void ActivityDetector::pushMagnitude(double magnitude) noexcept {
    const double d = magnitude - kGravityShift;
    if (m_filled == m_magnitudes.size()) {
        const double old = m_magnitudes[m_next];
        m_sum.add(-old);
        m_sumSq.add(-old * old);
    } else {
        ++m_filled;
    }
    m_magnitudes[m_next] = d;
    m_sum.add(d);
    m_sumSq.add(d * d);
    m_next = (m_next + 1) % m_magnitudes.size();
}

void ActivityDetector::pushAccelerometer(double tS, const Vector3& a) noexcept {
    if (!isFinite(a)) return;
    m_resampler.push(tS, norm(a), [this](double, double magnitude) { pushMagnitude(magnitude); });
}

std::optional<double> ActivityDetector::accelStdDev() const noexcept {
    if (m_filled < m_magnitudes.size()) return std::nullopt;
    const double n = static_cast<double>(m_filled);
    const double mean = m_sum.sum / n;
    return std::sqrt(std::max(0.0, m_sumSq.sum / n - mean * mean));
}

std::optional<ActivityEstimate> ActivityDetector::pushPressure(double tS, double hPa) noexcept {
    if (!std::isfinite(tS) || !std::isfinite(hPa) || !(hPa > 0.0)) return std::nullopt;
    if (m_pressureCount > 0 && !(tS > m_pressures[m_pressureHead].tS)) return std::nullopt;
    m_pressureHead = (m_pressureHead + 1) % kPressureCapacity;
    m_pressures[m_pressureHead] = {tS, hPa};
    m_pressureCount = std::min(m_pressureCount + 1, kPressureCapacity);

    // The newest reading at least one window old.
    std::optional<double> old;
    for (std::size_t back = 1; back < m_pressureCount; ++back) {
        const PressureSample& s = m_pressures[(m_pressureHead + kPressureCapacity - back) % kPressureCapacity];
        if (tS - s.tS >= m_config.windowS - 1e-9) {
            old = s.hPa;
            break;
        }
    }
    const std::optional<double> sigma = accelStdDev();
    if (!old || !sigma) return std::nullopt;
    ActivityEstimate e = classifyActivity(ActivityFeatures{*sigma, hPa - *old}, m_config);
    e.tS = tS;
    return e;
}

std::optional<ActivityEstimate> ActivityDetector::classifyNow(double tS) const noexcept {
    const std::optional<double> sigma = accelStdDev();
    if (!sigma) return std::nullopt;
    ActivityEstimate e = classifyActivity(ActivityFeatures{*sigma, std::nullopt}, m_config);
    e.tS = tS;
    return e;
}

}  // namespace libfloor::rt
