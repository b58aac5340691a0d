// SPDX-License-Identifier: Apache-2.0
#pragma once

// One hypothesis of where the pedestrian is (thesis 4.58, state of 1.1): the 3D position, the
// walking direction, and what the thesis keeps implicitly: the mesh triangle the particle is on
// (cached so that a move needs no search from scratch, L6425) or, for the grid transition, the
// grid vertex plus the two error terms Algorithm 1 carries between walks; and (ours) the errors
// of the walker's heading and step length, so that each hypothesis learns them as it survives.

#include <cstdint>

namespace libfloor::rt {

struct Particle {
    double x = 0.0;
    double y = 0.0;
    double z = 0.0;             // absolute height of the ground, from the triangle (barycentric) or vertex
    double heading = 0.0;       // radians, counter-clockwise from the plan's +x axis
    double weight = 0.0;        // normalized over the set after every update
    std::uint32_t cell = 0;     // mesh: triangle index; grid: vertex index
    std::uint16_t floor = 0;    // floorOfHeight(z)
    std::uint16_t reserved = 0;
    float barycentric[3] = {1.0f, 0.0f, 0.0f};  // mesh: weights of the triangle's corners
    float distanceError = 0.0f; // grid, Algorithm 1 ε_dist (overshoot of the previous walk)
    float headingError = 0.0f;  // grid, Algorithm 1 ε_head (cumulated requested − taken)
    // What this hypothesis believes of the walker's own sensors: the rotation vector's heading
    // error (radians, added to it) and the step length's scale (its gait).
    float headingBias = 0.0f;
    float stepScale = 1.0f;
    double zAnchor = 0.0;       // z when the barometer reference was last set
};

}  // namespace libfloor::rt
