// SPDX-License-Identifier: Apache-2.0
#pragma once

// Relative altitude from barometric pressure (thesis 2.5), standard atmosphere with the
// constants of table 2.2. Good for short-term "going up or down", not for absolute altitude
// (weather moves it by ~8 m an hour). Two artefacts of real sensors are handled:
//  - start-up: the first ~5 s can jump by about a floor, so they are discarded and the
//    reference is the first reading after them;
//  - noise: an exponential smoothing with time constant τ, whose delay on a steady climb is
//    exactly τ (reported by delayS()); it adds to the sensor's own lag of 2-3.4 s (thesis
//    6.2.5), which this class cannot remove.

#include <optional>

namespace libfloor::rt {

struct StandardAtmosphere {  // thesis table 2.2
    static constexpr double kT0 = 288.15;          // K, sea level
    static constexpr double kGasConstant = 8.31446;  // N·m/(mol·K)
    static constexpr double kGravity = 9.80665;    // m/s²
    static constexpr double kP0 = 1013.25;         // hPa, sea level
    static constexpr double kLapseRate = 0.0065;   // K/m
    static constexpr double kMolarMass = 0.02896;  // kg/mol
};

// (2.72): the altitude above the reference at pressure `hPa`, given the reference pressure.
double altitudeFromPressure(double hPa, double referenceHpa = StandardAtmosphere::kP0) noexcept;
// (2.71): the pressure `metres` above a reference of pressure `referenceHpa`.
double pressureFromAltitude(double metres, double referenceHpa = StandardAtmosphere::kP0) noexcept;
// (2.74): dp/dh at altitude h above sea level, hPa per metre (negative).
double pressureSensitivity(double metres) noexcept;

struct AltimeterConfig {
    double startupDiscardS = 5.0;
    double smoothingTauS = 1.0;
    double maxGapS = 5.0;  // a longer gap restarts the smoothing from the new reading
};

struct AltitudeReading {
    double tS = 0.0;
    double relativeAltitudeM = 0.0;  // above the reference, smoothed
    double pressureHpa = 0.0;        // smoothed
};

class BarometricAltimeter {
public:
    explicit BarometricAltimeter(AltimeterConfig config = {}) noexcept : m_config(config) {}

    // Nothing while the start-up period is discarded or for unusable input (not finite, not
    // positive, time going back).
    std::optional<AltitudeReading> pushPressure(double tS, double hPa) noexcept;

    std::optional<double> referenceHpa() const noexcept { return m_reference; }
    // Moves the reference to the current smoothed pressure (a sliding reference against drift).
    void rebase() noexcept;
    double delayS() const noexcept { return m_config.smoothingTauS; }
    const std::optional<AltitudeReading>& last() const noexcept { return m_last; }

private:
    AltimeterConfig m_config;
    std::optional<double> m_firstT;
    std::optional<double> m_reference;
    double m_smoothed = 0.0;
    double m_lastT = 0.0;
    std::optional<AltitudeReading> m_last;
};

}  // namespace libfloor::rt
