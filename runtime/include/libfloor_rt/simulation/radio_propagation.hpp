// SPDX-License-Identifier: Apache-2.0
#pragma once

// The simulator's own radio propagation, deliberately not the localizer's model: the
// localizer's predictions come from the bundle's fitted model, while the "real" signal here
// is that model's parameters plus what a fitted model never captures:
//  - every wall attenuates by its material's value plus a fixed random offset of its own
//    (walls of one material are never alike);
//  - log-normal shadowing that varies smoothly in space (a sum of random plane waves with
//    wavelengths of metres), fixed for the walk, plus fast fading per reading;
//  - the walker's body: a transmitter behind them is weaker (thesis L3114-3115);
//  - the receiver's sensitivity: weaker signals are not reported at all.
// Path loss is log-distance (2.87) with the distance clamped to ≥ 1 m.

#include <libfloor_rt/simulation/sim_random.hpp>
#include <libfloor_rt/simulation/simulation_scene.hpp>

#include <array>
#include <vector>

namespace libfloor::rt {

// The walls, each with its own attenuation offset and the height band of its storey.
class WallObstacles {
public:
    WallObstacles(const SimulationScene& scene, double offsetSigmaDb, SimRandom& random);

    // Sum over the walls the straight segment (x0, y0, z0) → (x1, y1, z1) passes through (at a
    // height within the wall's storey, as the bundle's models count them) of
    // attenuation[material] + that wall's offset (never > 0).
    double attenuationDb(double x0, double y0, double z0, double x1, double y1, double z1,
                         const std::array<double, kSimMaterialCount>& attenuation) const;

private:
    struct Wall {
        double x0, y0, x1, y1;
        double minX, minY, maxX, maxY;
        double bottom, top;
        std::uint8_t material;
        double offsetDb;
    };
    std::vector<Wall> m_walls;
};

// A smooth random field with standard deviation sigmaDb (random plane waves).
class ShadowingField {
public:
    ShadowingField() = default;
    ShadowingField(double sigmaDb, SimRandom& random);
    double at(double x, double y, double z) const noexcept;

private:
    struct Wave {
        double kx = 0.0, ky = 0.0, kz = 0.0, phase = 0.0;
    };
    double m_scale = 0.0;
    std::array<Wave, 8> m_waves{};
};

// Log-distance path loss with the distance clamped to ≥ 1 m.
double logDistanceDbm(double txPowerDbm, double exponent, double distanceM) noexcept;

}  // namespace libfloor::rt
