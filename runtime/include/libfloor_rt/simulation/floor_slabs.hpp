// SPDX-License-Identifier: Apache-2.0
#pragma once

// The floor slabs a straight radio path passes through. A slab lies at each floor's walking
// surface, over that floor's outline, and the top floor has a roof; this is how the bundle's
// models count floors, so split levels (a level beside another, half a storey up) attenuate
// by the slabs really in the way rather than by the difference of floor numbers.

#include <libfloor_rt/simulation/simulation_scene.hpp>

#include <vector>

namespace libfloor::rt {

class FloorSlabs {
public:
    FloorSlabs() = default;  // no slabs
    explicit FloorSlabs(const SimulationScene& scene);

    // Slabs whose plane the segment crosses at a point inside the slab's floor outline (a
    // floor without outlines has its slab everywhere, as in hand-built scenes).
    int crossed(double x0, double y0, double z0, double x1, double y1, double z1) const;

private:
    struct Slab {
        double z;
        std::size_t floor;
    };
    bool covers(std::size_t floor, double x, double y) const;

    std::vector<Slab> m_slabs;
    std::vector<std::vector<SimOutline>> m_outlines;  // by floor
};

}  // namespace libfloor::rt
