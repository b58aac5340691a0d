// SPDX-License-Identifier: Apache-2.0
#pragma once

// From the weighted particle set to one position (thesis 4.5.3):
//  - weightedMean: (4.76), the thesis's estimator; between two modes it lands between them,
//    possibly inside a wall (Fig. 4.11, outlook L13135).
//  - ClusterEstimator: ours, a discrete maximum of the density: the particles' weights binned
//    in cells of ~1 m per floor, the cell whose 3 × 3 neighbourhood holds the most weight is the
//    mode, and the estimate is the weighted mean of the particles within a radius of it (the
//    "spatially limited weighted average" of L8782, centred on the mode instead of the best
//    particle). If that mean is not on the walkable mesh it snaps to the nearest of those
//    particles, so the estimate is never inside a wall or between floors.
// Both report the spread of the whole set and the weight on the estimated floor.

#include <libfloor_rt/localizer/localizer_map.hpp>
#include <libfloor_rt/localizer/particle.hpp>
#include <libfloor_rt/nav_mesh_locator.hpp>

#include <cstdint>
#include <span>
#include <vector>

namespace libfloor::rt {

struct PositionEstimate {
    bool valid = false;
    std::int64_t tMs = 0;
    double x = 0.0;
    double y = 0.0;
    double z = 0.0;
    int floor = 0;
    double heading = 0.0;            // weighted circular mean, radians
    double sigmaM = 0.0;             // √(var x + var y) of the whole set
    double floorProbability = 0.0;   // weight on `floor`
    double effectiveSampleSize = 0.0;
    bool lost = false;               // the filter's deadlock detector fired in this update
    // The filter has used evidence of where it is (a known start, a Wi-Fi scan, a beacon or a GPS
    // fix) since it started. Before that, an unknown start is a guess over the whole building.
    bool fixed = false;
};

PositionEstimate weightedMean(std::span<const Particle> particles, std::size_t floorCount);

class ClusterEstimator {
public:
    ClusterEstimator(const LocalizerMap& map, double cellM, double radiusM);
    PositionEstimate estimate(std::span<const Particle> particles, const NavMeshLocator* locator);
    std::size_t workingSetBytes() const noexcept { return (m_weight.capacity() + m_touched.capacity()) * 8; }

private:
    std::int64_t cellOf(const Particle& p) const noexcept;

    std::size_t m_floorCount = 1;
    double m_minX = 0.0, m_minY = 0.0, m_cell = 1.0, m_radius = 3.0;
    std::int64_t m_columns = 1, m_rows = 1;
    std::vector<double> m_weight;          // per floor × row × column
    std::vector<std::int64_t> m_touched;
};

}  // namespace libfloor::rt
