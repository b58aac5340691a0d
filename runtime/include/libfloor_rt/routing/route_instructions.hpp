// SPDX-License-Identifier: Apache-2.0
#pragma once

// Turn-by-turn instructions a person can follow: "walk 20 m", "turn left at 1.12 Storage",
// "take the stairs 'stair-1' up to floor 'First floor'", "arrive at Kitchen". Rooms and points of
// interest near a turn serve as landmarks.

#include <libfloor_rt/map_bundle.hpp>
#include <libfloor_rt/routing/router.hpp>

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace libfloor::rt {

enum class InstructionKind : std::uint8_t {
    Walk = 0,      // go straight for `distance` metres
    Turn = 1,      // at the end of the previous walk
    Vertical = 2,  // stairs, escalator, ramp or elevator to another floor
    Arrive = 3,
};

struct RouteInstruction {
    InstructionKind kind = InstructionKind::Walk;
    std::string text;
    double distance = 0.0;     // metres walked (Walk) or along the stairs/ramp (Vertical)
    std::size_t point = 0;     // index into RouteResult::points where it applies
    std::uint16_t floor = 0;
    std::string landmark;      // place name used, may be empty
};

struct InstructionOptions {
    double turnAngleDeg = 30.0;      // smaller heading changes are "continue"
    double mergeDistance = 2.0;      // bends closer than this (around one corner) are one turn
    double landmarkDistance = 3.0;   // metres from the turn to a room outline or POI
};

// `destinationName`: used in the last instruction ("arrive at ..."), may be empty.
std::vector<RouteInstruction> describeRoute(const Router& router, const RouteResult& route, std::span<const BundlePlace> places,
                                            const std::string& destinationName = {}, const InstructionOptions& options = {});

}  // namespace libfloor::rt
