// SPDX-License-Identifier: Apache-2.0
#pragma once

// Wi-Fi scans and BLE beacon advertisements heard along a trajectory in a radio world
// (radio_world.hpp: what every transmitter sends, with walls, slabs and shadowing), plus what
// changes with every reading: fast fading, the walker's body (a transmitter more than 120° off
// the walking direction is weaker, thesis L3114-3115) and the receiver's sensitivity.
//  - Wi-Fi: a scan every 1-4 s (phones scan at 0.25-2.7 Hz, thesis table 6.12), one reading per
//    BSSID of every access point above the sensitivity (virtual APs of one radio differ by
//    ±1 dB), each reading missed with a small probability, RSSI an integer dBm, frequency a
//    2.4 GHz channel (1, 6 or 11) fixed per BSSID.
//  - BLE: every beacon advertises at ≈2 Hz (thesis L9401); the phone hears an advertisement
//    when it is above the sensitivity and not lost (a reception probability).

#include <libfloor_rt/sensors/sensor_events.hpp>
#include <libfloor_rt/simulation/radio_world.hpp>
#include <libfloor_rt/simulation/sim_random.hpp>
#include <libfloor_rt/simulation/simulation_scene.hpp>
#include <libfloor_rt/simulation/trajectory.hpp>

#include <cstddef>

namespace libfloor::rt {

struct WifiSynthesisOptions {
    double scanMinIntervalS = 1.0;
    double scanMaxIntervalS = 4.0;
    double sensitivityDbm = -90.0;
    double fastFadingSigmaDb = 2.0;   // per scan and AP (its BSSIDs differ by ±1 dB on top)
    double bodyShadowDb = -5.0;       // transmitter more than 120° off the walking direction
    double missProbability = 0.05;
    double phoneHeightM = 1.2;        // above the ground
    double phoneOffsetDb = 0.0;       // this phone reads every access point this much high (+) or low (−)
};

struct BleSynthesisOptions {
    double advertisingIntervalS = 0.5;
    double sensitivityDbm = -100.0;
    double fastFadingSigmaDb = 3.0;   // per advertisement
    double bodyShadowDb = -5.0;
    double receptionProbability = 0.8;
    double phoneHeightM = 1.2;
};

// `world` is drawRadioWorld(scene, ...). Returns the number of scans appended to `out`.
std::size_t synthesizeWifi(const Trajectory& trajectory, const SimulationScene& scene, const RadioWorld& world,
                           const WifiSynthesisOptions& options, double endS, SimRandom& random, SensorEventLog& out);

// Returns the number of advertisements appended to `out`.
std::size_t synthesizeBle(const Trajectory& trajectory, const SimulationScene& scene, const RadioWorld& world,
                          const BleSynthesisOptions& options, double endS, SimRandom& random, SensorEventLog& out);

}  // namespace libfloor::rt
