// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/simulation/magnetometer_synthesis.hpp>

#include <libfloor_rt/portable_math.hpp>
#include <libfloor_rt/simulation/imu_synthesis.hpp>

#include <cmath>
#include <numbers>

namespace libfloor::rt {

namespace {

bool disturbs(std::uint8_t material) {
    return material == 0 /* concrete */ || material == 5 /* metallized glass */ || material == 6 /* metal */;
}

}  // namespace

MagneticFieldModel::MagneticFieldModel(const SimulationScene& scene, const MagnetometerOptions& options, SimRandom& random)
    : m_earth{options.horizontalUt * portable::cos(scene.northAngleRad), options.horizontalUt * portable::sin(scene.northAngleRad),
              -options.verticalUt},
      m_phoneHeight(options.phoneHeightM) {
    for (const SimWall& w : scene.walls) {
        if (!disturbs(w.material)) continue;
        const double length = portable::hypot(w.x1 - w.x0, w.y1 - w.y0);
        const double elevation = w.floor >= 0 && static_cast<std::size_t>(w.floor) < scene.floors.size()
                                     ? scene.floors[static_cast<std::size_t>(w.floor)].elevation
                                     : 0.0;
        // A count with the right mean: the integer part plus one more with the fraction's probability.
        const double expected = length / options.spotSpacingM;
        const int count = static_cast<int>(expected) + (random.chance(expected - std::floor(expected)) ? 1 : 0);
        for (int i = 0; i < count; ++i) {
            const double f = random.uniform();
            const double sigma = random.uniform(0.5, 1.5);
            const double magnitude = random.uniform(options.spotMinUt, options.spotMaxUt);
            const double azimuth = random.uniform(0.0, 2.0 * std::numbers::pi);
            const double zComponent = random.uniform(-1.0, 1.0);
            const double horizontal = std::sqrt(1.0 - zComponent * zComponent);
            m_spots.push_back({w.x0 + (w.x1 - w.x0) * f, w.y0 + (w.y1 - w.y0) * f, elevation + random.uniform(0.3, 2.0),
                               1.0 / (2.0 * sigma * sigma),
                               Vector3{horizontal * portable::cos(azimuth), horizontal * portable::sin(azimuth), zComponent} * magnitude});
        }
    }
}

Vector3 MagneticFieldModel::fieldAt(const SimPoint& ground) const noexcept {
    Vector3 b = m_earth;
    const double z = ground.z + m_phoneHeight;
    for (const Spot& s : m_spots) {
        const double d2 = (s.x - ground.x) * (s.x - ground.x) + (s.y - ground.y) * (s.y - ground.y) + (s.z - z) * (s.z - z);
        const double e = d2 * s.inverseTwoSigmaSq;
        if (e < 12.0) b = b + s.field * portable::exp(-e);
    }
    return b;
}

void synthesizeMagnetometer(const Trajectory& trajectory, const PhonePoseModel& pose, const MagneticFieldModel& field,
                            const MagnetometerOptions& options, double endS, SimRandom& random, SensorEventLog& out) {
    if (!(options.rateHz > 0.0)) return;
    const double interval = 1.0 / options.rateHz;
    for (double t = random.uniform(0.0, interval); t <= endS; t += interval * random.uniform(0.95, 1.05)) {
        const TrajectoryState state = trajectory.at(t);
        Vector3 m = rotate(conjugate(pose.orientation(state, t)), field.fieldAt(state.position));
        for (double& c : m) c = quantize(c + options.noiseUt * random.normal(), 1e-3);
        out.events.emplace_back(MagnetometerEvent{{static_cast<std::int64_t>(std::floor(t * 1000.0)), std::llround(t * 1e9)}, m});
    }
}

}  // namespace libfloor::rt
