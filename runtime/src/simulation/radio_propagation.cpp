// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/simulation/radio_propagation.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace libfloor::rt {

namespace {

double orient(double ax, double ay, double bx, double by, double cx, double cy) {
    return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
}

bool segmentsCross(double ax, double ay, double bx, double by, double cx, double cy, double dx, double dy) {
    const double d1 = orient(cx, cy, dx, dy, ax, ay);
    const double d2 = orient(cx, cy, dx, dy, bx, by);
    const double d3 = orient(ax, ay, bx, by, cx, cy);
    const double d4 = orient(ax, ay, bx, by, dx, dy);
    return ((d1 > 0.0) != (d2 > 0.0)) && ((d3 > 0.0) != (d4 > 0.0)) && d1 != 0.0 && d2 != 0.0;
}

}  // namespace

WallObstacles::WallObstacles(const SimulationScene& scene, double offsetSigmaDb, SimRandom& random) {
    int floors = static_cast<int>(scene.floors.size());
    for (const SimWall& w : scene.walls) floors = std::max(floors, w.floor + 1);
    m_byFloor.resize(static_cast<std::size_t>(std::max(floors, 0)));
    for (const SimWall& w : scene.walls) {
        if (w.floor < 0) continue;
        m_byFloor[static_cast<std::size_t>(w.floor)].push_back({w.x0, w.y0, w.x1, w.y1, std::min(w.x0, w.x1), std::min(w.y0, w.y1),
                                                               std::max(w.x0, w.x1), std::max(w.y0, w.y1), w.material,
                                                               offsetSigmaDb * random.normal()});
    }
}

double WallObstacles::attenuationDb(int floorA, double x0, double y0, int floorB, double x1, double y1,
                                    const std::array<double, kSimMaterialCount>& attenuation) const {
    const double minX = std::min(x0, x1), maxX = std::max(x0, x1);
    const double minY = std::min(y0, y1), maxY = std::max(y0, y1);
    double total = 0.0;
    const auto onFloor = [&](int floor) {
        if (floor < 0 || static_cast<std::size_t>(floor) >= m_byFloor.size()) return;
        for (const Wall& w : m_byFloor[static_cast<std::size_t>(floor)]) {
            if (w.maxX < minX || w.minX > maxX || w.maxY < minY || w.minY > maxY) continue;
            if (!segmentsCross(x0, y0, x1, y1, w.x0, w.y0, w.x1, w.y1)) continue;
            total += std::min(0.0, attenuation[std::min<std::size_t>(w.material, kSimMaterialCount - 1)] + w.offsetDb);
        }
    };
    onFloor(floorA);
    if (floorB != floorA) onFloor(floorB);
    return total;
}

ShadowingField::ShadowingField(double sigmaDb, SimRandom& random) {
    m_scale = sigmaDb * std::sqrt(2.0 / static_cast<double>(m_waves.size()));
    for (Wave& w : m_waves) {
        const double wavelength = random.uniform(4.0, 15.0);
        const double k = 2.0 * std::numbers::pi / wavelength;
        const double azimuth = random.uniform(0.0, 2.0 * std::numbers::pi);
        const double elevation = random.uniform(-0.3, 0.3);
        w.kx = k * std::cos(elevation) * std::cos(azimuth);
        w.ky = k * std::cos(elevation) * std::sin(azimuth);
        w.kz = k * std::sin(elevation);
        w.phase = random.uniform(0.0, 2.0 * std::numbers::pi);
    }
}

double ShadowingField::at(double x, double y, double z) const noexcept {
    double sum = 0.0;
    for (const Wave& w : m_waves) sum += std::cos(w.kx * x + w.ky * y + w.kz * z + w.phase);
    return m_scale * sum;
}

double logDistanceDbm(double txPowerDbm, double exponent, double distanceM) noexcept {
    return txPowerDbm - 10.0 * exponent * std::log10(std::max(distanceM, 1.0));
}

}  // namespace libfloor::rt
