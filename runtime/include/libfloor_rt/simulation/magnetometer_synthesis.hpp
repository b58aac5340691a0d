// SPDX-License-Identifier: Apache-2.0
#pragma once

// Magnetometer readings along a trajectory: the earth's field (horizontal component towards
// magnetic north, at the building's north angle, and a downward vertical component; ≈45 µT as
// measured indoors, thesis L10906), plus indoor disturbances, rotated into the device frame,
// plus noise. Disturbances (reinforced concrete, metal, metallized glass, thesis L2303-2306) are
// fixed random field vectors of 5-30 µT at spots along the walls of those materials, each
// fading with distance as a Gaussian of 0.5-1.5 m: the compass is off near them and fine in
// open space, as on the thesis's walks.

#include <libfloor_rt/sensors/sensor_events.hpp>
#include <libfloor_rt/simulation/phone_pose.hpp>
#include <libfloor_rt/simulation/sim_random.hpp>
#include <libfloor_rt/simulation/simulation_scene.hpp>
#include <libfloor_rt/simulation/trajectory.hpp>

#include <vector>

namespace libfloor::rt {

struct MagnetometerOptions {
    double rateHz = 50.0;
    double horizontalUt = 20.0;
    double verticalUt = 40.0;      // downward (northern hemisphere)
    double noiseUt = 0.4;          // σ per axis
    double spotSpacingM = 6.0;     // along disturbing walls, on average
    double spotMinUt = 5.0;
    double spotMaxUt = 30.0;
    double phoneHeightM = 1.2;
};

class MagneticFieldModel {
public:
    MagneticFieldModel(const SimulationScene& scene, const MagnetometerOptions& options, SimRandom& random);

    // World-frame field (x, y as the plan, z up) at a phone `phoneHeightM` above `ground`.
    Vector3 fieldAt(const SimPoint& ground) const noexcept;
    std::size_t spotCount() const noexcept { return m_spots.size(); }

private:
    struct Spot {
        double x, y, z;
        double inverseTwoSigmaSq;
        Vector3 field;
    };
    Vector3 m_earth;
    double m_phoneHeight;
    std::vector<Spot> m_spots;
};

void synthesizeMagnetometer(const Trajectory& trajectory, const PhonePoseModel& pose, const MagneticFieldModel& field,
                            const MagnetometerOptions& options, double endS, SimRandom& random, SensorEventLog& out);

}  // namespace libfloor::rt
