// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Signal-strength prediction (thesis 2.7.2): log-distance (2.87) extended by attenuations for
// the obstacles on the straight line from the transmitter (2.88–2.89):
//
//   P(ρ•) = P0 − 10·γ·log10(max(‖ρ − ρ•‖, 1 m)) + φ_slab·n_slab + Σ_class φ_class·n_class
//
// The distance is clamped to at least 1 m (the reference distance d0): the thesis leaves the
// near field open, and without a clamp the prediction exceeds P0 and is singular at the AP.
// Attenuations φ are negative dB values added once per obstacle crossed, as in the thesis.

#include <libfloor/diagnostics.hpp>
#include <libfloor/model/building.hpp>
#include <libfloor/wifi/model_kind.hpp>
#include <libfloor/wifi/obstacle_counts.hpp>
#include <libfloor/wifi/wifi_environment.hpp>

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace libfloor {

inline constexpr double kMinimumDistance = 1.0;  // metres, the clamp above

// One parameter set ψ: what a model needs at one place. The position is absolute.
struct PropagationParams {
    Vec3 position;
    double txPower = -40.0;
    double exponent = 2.0;
    double slabAttenuation = 0.0;
    std::array<double, kObstacleClassCount> wallAttenuation{};
    friend bool operator==(const PropagationParams&, const PropagationParams&) = default;
};

// The empiric choice of oELD: P0 = −40 dBm and γ = 3 for every AP (thesis L11559–11563); walls
// with the example attenuations of Fig. 2.23 (drywall −1, door −3, window/glass −4, concrete
// −8 dB). Slabs, brick, wood, metallized glass, metal and unknown have no thesis value: they use
// the values in docs/wifi-models.md (slab −8 like concrete, metallized glass −10 from "≥ 10 dB").
PropagationParams empiricParams(Vec3 position);

// The predicted RSSI in dBm at an absolute point.
double predictRssi(const WifiEnvironment& environment, const PropagationParams& params, const WifiModelTraits& traits,
                   Vec3 point);
// The same with the obstacles already counted (what the fitting uses).
double predictRssi(const PropagationParams& params, double distance, const ObstacleCounts& counts);

// One access point's model of one kind, ready for prediction: one parameter set for the whole
// building and/or (regional kinds) one per floor, indexed by the environment's floor index.
struct AccessPointModel {
    std::string accessPointId;
    WifiModelKind kind = WifiModelKind::Ld;
    WifiModelTraits traits;
    std::optional<PropagationParams> everywhere;
    std::vector<std::optional<PropagationParams>> perFloor;

    // The set that applies on a floor: that floor's own, else the building-wide one.
    const PropagationParams* paramsFor(std::size_t floor) const;
};

// nullopt when the model has no parameter set for the query's floor.
std::optional<double> predictRssi(const WifiEnvironment& environment, const AccessPointModel& model, std::size_t floor,
                                  Vec3 point);

// Reads the entries of `kind` from an access point's models. nullopt (with an error naming the
// access point and the entry's JSON pointer) when there is none or one is unusable: no
// position, an unknown floor or region, an unknown material name.
std::optional<AccessPointModel> compileAccessPointModel(const WifiEnvironment& environment, const Building& building,
                                                        std::size_t accessPointIndex, WifiModelKind kind,
                                                        std::vector<Diagnostic>& diagnostics);

// Writes a parameter set as a WifiModelParams entry (position floor-local on the floor whose
// storey holds it; only the attenuations the kind uses are written).
WifiModelParams toWifiModelParams(const WifiEnvironment& environment, const PropagationParams& params,
                                  WifiModelKind kind, const std::string& region);

// The floor whose storey (elevation to elevation + height) holds an absolute z; below the lowest
// floor the lowest, above the highest the highest.
std::size_t storeyOf(const WifiEnvironment& environment, double z);

}  // namespace libfloor
