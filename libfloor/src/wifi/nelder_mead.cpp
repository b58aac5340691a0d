// SPDX-License-Identifier: GPL-3.0-or-later
#include "nelder_mead.hpp"

#include <algorithm>
#include <cmath>

namespace libfloor::detail {

NelderMeadResult minimizeNelderMead(const std::function<double(const std::array<double, 3>&)>& objective,
                                    const std::array<double, 3>& start, const std::array<double, 3>& step,
                                    int maxEvaluations, double tolerance) {
    using Point = std::array<double, 3>;
    constexpr std::size_t kVertices = 4;
    std::array<Point, kVertices> simplex{};
    std::array<double, kVertices> value{};
    int evaluations = 0;
    auto eval = [&](const Point& p) {
        ++evaluations;
        return objective(p);
    };
    simplex[0] = start;
    for (std::size_t i = 0; i < 3; ++i) {
        simplex[i + 1] = start;
        simplex[i + 1][i] += step[i];
    }
    for (std::size_t i = 0; i < kVertices; ++i) value[i] = eval(simplex[i]);

    auto combine = [](const Point& a, const Point& b, double t) {  // a + t (b − a)
        return Point{a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])};
    };
    while (evaluations < maxEvaluations) {
        std::array<std::size_t, kVertices> order{0, 1, 2, 3};
        std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return value[a] < value[b]; });
        std::array<Point, kVertices> sorted{};
        std::array<double, kVertices> sortedValue{};
        for (std::size_t i = 0; i < kVertices; ++i) {
            sorted[i] = simplex[order[i]];
            sortedValue[i] = value[order[i]];
        }
        simplex = sorted;
        value = sortedValue;

        double size = 0.0;
        for (std::size_t i = 1; i < kVertices; ++i) {
            for (std::size_t k = 0; k < 3; ++k) size = std::max(size, std::abs(simplex[i][k] - simplex[0][k]));
        }
        if (size < tolerance) break;

        Point centroid{0, 0, 0};
        for (std::size_t i = 0; i < 3; ++i) {
            for (std::size_t k = 0; k < 3; ++k) centroid[k] += simplex[i][k] / 3.0;
        }
        const Point reflected = combine(centroid, simplex[3], -1.0);
        const double fr = eval(reflected);
        if (fr < value[0]) {
            const Point expanded = combine(centroid, simplex[3], -2.0);
            const double fe = eval(expanded);
            if (fe < fr) { simplex[3] = expanded; value[3] = fe; }
            else { simplex[3] = reflected; value[3] = fr; }
            continue;
        }
        if (fr < value[2]) {
            simplex[3] = reflected;
            value[3] = fr;
            continue;
        }
        const bool outside = fr < value[3];
        const Point contracted = outside ? combine(centroid, reflected, 0.5) : combine(centroid, simplex[3], 0.5);
        const double fc = eval(contracted);
        if (fc < (outside ? fr : value[3])) {
            simplex[3] = contracted;
            value[3] = fc;
            continue;
        }
        for (std::size_t i = 1; i < kVertices; ++i) {
            simplex[i] = combine(simplex[0], simplex[i], 0.5);
            value[i] = eval(simplex[i]);
        }
    }
    std::size_t best = 0;
    for (std::size_t i = 1; i < kVertices; ++i) {
        if (value[i] < value[best]) best = i;
    }
    return {simplex[best], value[best], evaluations};
}

}  // namespace libfloor::detail
