// SPDX-License-Identifier: GPL-3.0-or-later
#include <libfloor/wifi/interpolation_error.hpp>

#include "parallel_for.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <random>
#include <stdexcept>

namespace libfloor {
namespace {

double uniform01(std::mt19937_64& rng) { return (static_cast<double>(rng() >> 11) + 0.5) * 0x1.0p-53; }

// The value at rank q·(n−1) of sorted values (nearest rank below, as for the p95 of a CDF).
double quantile(std::vector<double>& sorted, double q) {
    if (sorted.empty()) return 0.0;
    const auto rank = static_cast<std::size_t>(std::floor(q * static_cast<double>(sorted.size() - 1)));
    return sorted[rank];
}

}  // namespace

InterpolationErrorStats measureInterpolationError(const WifiEnvironment& environment,
                                                  const std::vector<AccessPointModel>& models,
                                                  const std::vector<PredictionPoint>& vertices,
                                                  const std::vector<double>& vertexPredictions,
                                                  const std::vector<InterpolationTriangle>& triangles,
                                                  const InterpolationErrorOptions& options) {
    const std::size_t modelCount = models.size();
    if (vertexPredictions.size() != vertices.size() * modelCount) {
        throw std::invalid_argument("measureInterpolationError: vertex predictions do not match vertices x models");
    }
    for (const InterpolationTriangle& t : triangles) {
        for (std::uint32_t v : t.vertex) {
            if (v >= vertices.size()) throw std::invalid_argument("measureInterpolationError: vertex index out of range");
        }
    }
    const int samples = std::max(options.samplesPerTriangle, 0);
    std::vector<std::vector<double>> errorsPerTriangle(triangles.size());
    detail::parallelFor(0, triangles.size(), 16, [&](std::size_t rangeBegin, std::size_t rangeEnd) {
        for (std::size_t t = rangeBegin; t != rangeEnd; ++t) {
            const InterpolationTriangle& triangle = triangles[t];
            std::mt19937_64 rng(options.seed * 0x9E3779B97F4A7C15ull + t);
            std::vector<double>& errors = errorsPerTriangle[t];
            for (int s = 0; s < samples; ++s) {
                // Uniform in the triangle: fold the unit square onto it.
                double u = uniform01(rng);
                double v = uniform01(rng);
                if (u + v > 1.0) {
                    u = 1.0 - u;
                    v = 1.0 - v;
                }
                const std::array<double, 3> weight{1.0 - u - v, u, v};
                Vec3 point;
                for (int k = 0; k < 3; ++k) point = point + vertices[triangle.vertex[k]].position * weight[k];
                for (std::size_t m = 0; m < modelCount; ++m) {
                    const std::optional<double> direct = predictRssi(environment, models[m], triangle.floor, point);
                    double interpolated = 0.0;
                    bool complete = direct.has_value();
                    for (int k = 0; k < 3 && complete; ++k) {
                        const double value = vertexPredictions[triangle.vertex[k] * modelCount + m];
                        complete = std::isfinite(value);
                        interpolated += weight[k] * value;
                    }
                    if (!complete) continue;
                    if (*direct < options.minRssi && interpolated < options.minRssi) continue;
                    errors.push_back(std::abs(interpolated - *direct));
                }
            }
        }
    });
    std::vector<double> all;
    for (const auto& e : errorsPerTriangle) all.insert(all.end(), e.begin(), e.end());
    InterpolationErrorStats stats;
    stats.samples = all.size();
    if (all.empty()) return stats;
    double sum = 0.0;
    for (double e : all) sum += e;
    stats.mean = sum / static_cast<double>(all.size());
    std::sort(all.begin(), all.end());
    stats.median = quantile(all, 0.5);
    stats.p95 = quantile(all, 0.95);
    stats.max = all.back();
    return stats;
}

}  // namespace libfloor
