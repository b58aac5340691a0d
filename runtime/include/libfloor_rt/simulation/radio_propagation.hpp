// SPDX-License-Identifier: Apache-2.0
#pragma once

// The pieces of the simulator's own radio propagation (radio_world.hpp puts them together):
//  - walls that attenuate by their material's loss plus a fixed random offset of their own
//    (walls of one material are never alike), counted within their storey's height band;
//  - log-normal shadowing correlated in space: a Gaussian random field with the exponential
//    (Gudmundson) correlation exp(−d / L);
//  - log-distance path loss (2.87) with the distance clamped to ≥ 1 m.

#include <libfloor_rt/simulation/sim_random.hpp>
#include <libfloor_rt/simulation/simulation_scene.hpp>

#include <array>
#include <cstddef>
#include <vector>

namespace libfloor::rt {

// The walls, each with its own attenuation offset and the height band of its storey.
class WallObstacles {
public:
    WallObstacles() = default;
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

// A stationary Gaussian random field with standard deviation sigmaDb and the correlation
// exp(−|Δ| / correlationLengthM) between two points of 3D distance |Δ|, as a sum of random
// Fourier features: f(p) = σ √(2/M) Σ cos(k_m · p + φ_m) with φ_m uniform and k_m drawn from
// the exponential kernel's spectral density, a multivariate Cauchy distribution
// (k = g / (L |g0|), g ~ N(0, I₃), g0 ~ N(0, 1)), so that E[f(p) f(p + Δ)] = σ² exp(−|Δ| / L).
// Deterministic for a random stream, O(M) per point, no grid and no bounds.
class ShadowingField {
public:
    ShadowingField() = default;
    ShadowingField(double sigmaDb, double correlationLengthM, std::size_t features, SimRandom& random);
    double at(double x, double y, double z) const noexcept;

private:
    struct Wave {
        double kx = 0.0, ky = 0.0, kz = 0.0, phase = 0.0;
    };
    double m_scale = 0.0;
    std::vector<Wave> m_waves;
};

// Log-distance path loss with the distance clamped to ≥ 1 m.
double logDistanceDbm(double txPowerDbm, double exponent, double distanceM) noexcept;

}  // namespace libfloor::rt
