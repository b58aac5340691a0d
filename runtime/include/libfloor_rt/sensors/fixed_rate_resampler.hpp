// SPDX-License-Identifier: Apache-2.0
#pragma once

// Resampling of an irregular sensor stream onto a fixed-rate grid. Phones deliver aperiodic
// samples (older ones very much so), but frequency filters need equidistant input. Between two
// input samples the value is interpolated linearly; across a gap longer than `maxGapS` nothing
// is invented: the grid restarts at the next sample. Samples that go back in time, repeat a
// time or are not finite are dropped and counted. O(1) per sample, no allocation.

#include <libfloor_rt/sensors/vector3.hpp>

#include <cmath>
#include <cstddef>
#include <cstdint>

namespace libfloor::rt {

struct ResamplerConfig {
    double rateHz = 100.0;  // the thesis resamples the accelerometer to 100 Hz
    double maxGapS = 0.25;  // longer gaps restart the grid instead of interpolating
};

struct ResamplerCounts {
    std::size_t accepted = 0;
    std::size_t emitted = 0;
    std::size_t droppedNotFinite = 0;
    std::size_t droppedBackwards = 0;  // time went back or did not advance
    std::size_t gapResets = 0;
};

inline bool isFiniteValue(double v) noexcept { return std::isfinite(v); }
inline bool isFiniteValue(const Vector3& v) noexcept { return isFinite(v); }

template <typename T>
class FixedRateResampler {
public:
    explicit FixedRateResampler(ResamplerConfig config = {}) noexcept
        : m_config(config), m_periodS(1.0 / (config.rateHz > 0.0 ? config.rateHz : 100.0)) {}

    // Feeds one sample; calls emit(tS, value) for every grid point up to tS. Returns false when
    // the sample was dropped.
    template <typename Emit>
    bool push(double tS, const T& value, Emit&& emit) {
        if (!std::isfinite(tS) || !isFiniteValue(value)) {
            ++m_counts.droppedNotFinite;
            return false;
        }
        if (m_hasLast && !(tS > m_lastT)) {
            ++m_counts.droppedBackwards;
            return false;
        }
        ++m_counts.accepted;
        if (!m_hasLast || tS - m_lastT > m_config.maxGapS) {
            if (m_hasLast) ++m_counts.gapResets;
            m_hasLast = true;
            m_lastT = tS;
            m_lastValue = value;
            m_gridStartT = tS;
            m_gridIndex = 0;
            emitAt(m_gridStartT, value, emit);
            return true;
        }
        // Grid points in (m_lastT, tS]: interpolate between the previous and this sample.
        while (true) {
            const double tGrid = m_gridStartT + static_cast<double>(m_gridIndex + 1) * m_periodS;
            if (tGrid > tS + 1e-12) break;
            const double f = (tGrid - m_lastT) / (tS - m_lastT);
            ++m_gridIndex;
            emitAt(tGrid, m_lastValue + (value - m_lastValue) * f, emit);
        }
        m_lastT = tS;
        m_lastValue = value;
        return true;
    }

    void reset() noexcept { m_hasLast = false; }
    double periodS() const noexcept { return m_periodS; }
    const ResamplerCounts& counts() const noexcept { return m_counts; }

private:
    template <typename Emit>
    void emitAt(double tS, const T& value, Emit& emit) {
        ++m_counts.emitted;
        emit(tS, value);
    }

    ResamplerConfig m_config;
    double m_periodS;
    bool m_hasLast = false;
    double m_lastT = 0.0;
    T m_lastValue{};
    double m_gridStartT = 0.0;
    std::int64_t m_gridIndex = 0;  // index of the last emitted grid point
    ResamplerCounts m_counts;
};

}  // namespace libfloor::rt
