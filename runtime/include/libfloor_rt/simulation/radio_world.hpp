// SPDX-License-Identifier: Apache-2.0
#pragma once

// The simulated radio world: what every access point and beacon really sends, drawn once per
// world from its own seed, never taken from a fitted model. A localizer scored on a simulated
// walk must not be scored against its own assumptions, so nothing the bundle's Wi-Fi fit
// produced (P0, γ, slab and wall losses, predictions) is used as the truth. Kept from the
// building as built: the floors, slabs and walls with their materials, the BSSIDs, the known
// access point positions and the beacons' positions and advertised tx power.
//
// Per access point, drawn around physically plausible values by the spread fitted models show
// (the thesis's example P0 −40 dBm and γ 2.2–3, Fig. 2.22/2.23 and L11461-11463; fitted P0
// −40 to −20 dBm, L3240-3244; floor losses of 10–20 dB and the literature's wall losses of
// Table 2.5):
//   P0    ~ N(−40, 5²) dBm                          γ ~ N(2.5, 0.4²), at least 1.5
//   slab  ~ N(−15, 4²) dB per slab the ray crosses
//   wall  ~ N(mean_m, sd_m²) dB per wall of material m (means: the thesis's examples, Fig. 2.23,
//          extended; sds: the spread between the sources of Table 2.5)
//   every draw clamped to mean ± 2.5 sd, losses never > 0;
//   shadowing: a Gaussian random field of its own (σ 4 dB, exponential correlation over 3 m).
// Per wall (shared by every transmitter): an offset N(0, 2²) dB on its material's loss.
// Per beacon: P0 ~ N(advertised tx power, 3²) dBm (a phone's reading at 1 m differs from the
// calibrated value), γ, slab and wall losses as for access points, shadowing σ 3 dB.
// An access point whose position the bundle's fit estimated (BundleAccessPoint::
// positionEstimated: the building gave none) stands at that estimate moved by N(0, 2²) m per
// horizontal axis and N(0, 0.5²) m vertically: a fit's position error is metres.
// Fast fading, the body and the receiver are per reading (radio_synthesis.hpp).
//
// Every transmitter draws from its own stream (world seed, its id), so adding one to a
// building leaves the others' worlds as they were.

#include <libfloor_rt/simulation/floor_slabs.hpp>
#include <libfloor_rt/simulation/radio_propagation.hpp>
#include <libfloor_rt/simulation/simulation_scene.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace libfloor::rt {

struct NormalPrior {
    double mean = 0.0;
    double sd = 0.0;
};

struct RadioWorldOptions {
    std::optional<std::uint64_t> seed;  // nullopt: the walk's seed (SimulationOptions::seed)
    NormalPrior txPowerDbm{-40.0, 5.0};
    NormalPrior exponent{2.5, 0.4};
    double minExponent = 1.5;
    NormalPrior slabLossDb{-15.0, 4.0};
    // concrete, brick, drywall, wood, glass, metallized glass, metal, unknown
    std::array<NormalPrior, kSimMaterialCount> wallLossDb{{{-8.0, 3.0},
                                                           {-6.0, 1.5},
                                                           {-1.0, 0.5},
                                                           {-3.0, 1.0},
                                                           {-4.0, 2.0},
                                                           {-12.0, 3.0},
                                                           {-15.0, 4.0},
                                                           {-3.0, 1.5}}};
    double clampSds = 2.5;              // every draw within mean ± clampSds · sd
    double wallOffsetSdDb = 2.0;        // per wall, shared by every transmitter
    double shadowingSdDb = 4.0;         // Wi-Fi
    double bleShadowingSdDb = 3.0;
    double shadowingCorrelationM = 3.0;  // L in exp(−d / L)
    std::size_t shadowingFeatures = 256;
    double beaconTxPowerSdDb = 3.0;     // around the beacon's advertised tx power
    double estimatedPositionSdM = 2.0;  // per horizontal axis, APs the fit placed
    double estimatedHeightSdM = 0.5;
};

// Empty when usable, else which option is wrong and why.
std::string checkRadioWorldOptions(const RadioWorldOptions& options);

// What one transmitter really sends.
struct RadioTransmitter {
    double x = 0.0, y = 0.0, z = 0.0;  // absolute, metres
    double txPowerDbm = -40.0;         // P0 at 1 m
    double exponent = 2.5;
    double slabLossDb = -15.0;         // per slab crossed (≤ 0)
    std::array<double, kSimMaterialCount> wallLossDb{};  // per wall crossed, by material (≤ 0)
    ShadowingField shadowing;
};

struct RadioWorld {
    std::uint64_t seed = 0;
    std::vector<RadioTransmitter> accessPoints;  // scene.accessPoints' order
    std::vector<RadioTransmitter> beacons;       // scene.beacons' order
    WallObstacles walls;                         // with their offsets
    FloorSlabs slabs;
    std::size_t movedAccessPoints = 0;           // at an estimated position, moved

    // The mean RSSI (dBm) of transmitter t at a receiver at (x, y, z): path loss, walls, slabs
    // and shadowing; no fast fading, no body.
    double meanRssiDbm(const RadioTransmitter& t, double x, double y, double z) const;
};

// Options that fail checkRadioWorldOptions are used clamped (sds < 0 as 0).
RadioWorld drawRadioWorld(const SimulationScene& scene, const RadioWorldOptions& options, std::uint64_t seed);

// How the world was drawn, one line each (for a simulated log's header comments).
std::vector<std::string> describeRadioWorld(const RadioWorld& world, const RadioWorldOptions& options);

}  // namespace libfloor::rt
