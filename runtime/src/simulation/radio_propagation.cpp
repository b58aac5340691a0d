// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/simulation/radio_propagation.hpp>

#include <libfloor_rt/portable_math.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

namespace libfloor::rt {

namespace {

double orient(double ax, double ay, double bx, double by, double cx, double cy) {
    return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
}

// Where along a → b the segment crosses c → d (0..1), or nothing when it does not.
std::optional<double> crossingAt(double ax, double ay, double bx, double by, double cx, double cy, double dx, double dy) {
    const double d1 = orient(cx, cy, dx, dy, ax, ay);
    const double d2 = orient(cx, cy, dx, dy, bx, by);
    const double d3 = orient(ax, ay, bx, by, cx, cy);
    const double d4 = orient(ax, ay, bx, by, dx, dy);
    if (!(((d1 > 0.0) != (d2 > 0.0)) && ((d3 > 0.0) != (d4 > 0.0)) && d1 != 0.0 && d2 != 0.0)) return std::nullopt;
    return d1 / (d1 - d2);
}

}  // namespace

WallObstacles::WallObstacles(const SimulationScene& scene, double offsetSigmaDb, SimRandom& random) {
    constexpr double kInf = std::numeric_limits<double>::infinity();
    for (const SimWall& w : scene.walls) {
        if (w.floor < 0) continue;
        // A wall stands on its floor's walking surface and reaches the storey's height; walls
        // of floors the scene does not list have no known height and block at every height.
        const bool known = static_cast<std::size_t>(w.floor) < scene.floors.size();
        const SimFloor* f = known ? &scene.floors[static_cast<std::size_t>(w.floor)] : nullptr;
        const double bottom = f ? f->elevation : -kInf;
        const double top = f ? f->elevation + (f->height > 0.0 ? f->height : 3.0) : kInf;
        m_walls.push_back({w.x0, w.y0, w.x1, w.y1, std::min(w.x0, w.x1), std::min(w.y0, w.y1), std::max(w.x0, w.x1),
                           std::max(w.y0, w.y1), bottom, top, w.material, offsetSigmaDb * random.normal()});
    }
}

double WallObstacles::attenuationDb(double x0, double y0, double z0, double x1, double y1, double z1,
                                    const std::array<double, kSimMaterialCount>& attenuation) const {
    const double minX = std::min(x0, x1), maxX = std::max(x0, x1);
    const double minY = std::min(y0, y1), maxY = std::max(y0, y1);
    const double minZ = std::min(z0, z1), maxZ = std::max(z0, z1);
    double total = 0.0;
    for (const Wall& w : m_walls) {
        if (w.maxX < minX || w.minX > maxX || w.maxY < minY || w.minY > maxY || w.top < minZ || w.bottom > maxZ) continue;
        const std::optional<double> t = crossingAt(x0, y0, x1, y1, w.x0, w.y0, w.x1, w.y1);
        if (!t) continue;
        // The ray passes over or under a wall of another storey.
        const double z = z0 + *t * (z1 - z0);
        if (z < w.bottom || z > w.top) continue;
        total += std::min(0.0, attenuation[std::min<std::size_t>(w.material, kSimMaterialCount - 1)] + w.offsetDb);
    }
    return total;
}

ShadowingField::ShadowingField(double sigmaDb, double correlationLengthM, std::size_t features, SimRandom& random) {
    if (!(sigmaDb > 0.0) || !(correlationLengthM > 0.0) || features == 0) return;  // no shadowing
    m_scale = sigmaDb * std::sqrt(2.0 / static_cast<double>(features));
    m_waves.resize(features);
    for (Wave& w : m_waves) {
        const double gx = random.normal(), gy = random.normal(), gz = random.normal();
        // |g0| is never exactly 0 (Box-Muller's radius is > 0, its cosine almost never 0), and
        // a huge wave number is what the kernel's roughness at d → 0 asks for.
        const double g0 = std::max(std::abs(random.normal()), 1e-12);
        const double scale = 1.0 / (correlationLengthM * g0);
        w.kx = gx * scale;
        w.ky = gy * scale;
        w.kz = gz * scale;
        w.phase = random.uniform(0.0, 2.0 * std::numbers::pi);
    }
}

double ShadowingField::at(double x, double y, double z) const noexcept {
    double sum = 0.0;
    for (const Wave& w : m_waves) sum += portable::cos(w.kx * x + w.ky * y + w.kz * z + w.phase);
    return m_scale * sum;
}

double logDistanceDbm(double txPowerDbm, double exponent, double distanceM) noexcept {
    return txPowerDbm - 10.0 * exponent * portable::log10(std::max(distanceM, 1.0));
}

}  // namespace libfloor::rt
