// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// A small Nelder–Mead downhill simplex (the optimiser the thesis names for LD, L4165–4167), used
// for the transmitter position, where the error jumps at every wall and slab and has no
// gradient. Standard coefficients; ties keep the earlier vertex, so runs are reproducible.

#include <array>
#include <functional>

namespace libfloor::detail {

struct NelderMeadResult {
    std::array<double, 3> point{};
    double value = 0.0;
    int evaluations = 0;
};

NelderMeadResult minimizeNelderMead(const std::function<double(const std::array<double, 3>&)>& objective,
                                    const std::array<double, 3>& start, const std::array<double, 3>& step,
                                    int maxEvaluations, double tolerance);

}  // namespace libfloor::detail
