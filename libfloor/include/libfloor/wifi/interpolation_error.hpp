// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// How well predictions stored at the vertices of a triangle mesh (the navigation mesh, thesis
// 3.6 and 5.4) stand in for the model between them: at random points inside each triangle, the
// barycentric interpolation of the three vertex values is compared with the model evaluated
// directly there. Walls and slabs make the model jump along their "shadow" lines, which cut
// through triangles, so the error is heavy-tailed: the statistics report median, p95 and max.

#include <libfloor/wifi/precomputed_predictions.hpp>
#include <libfloor/wifi/propagation_model.hpp>
#include <libfloor/wifi/wifi_environment.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace libfloor {

struct InterpolationTriangle {
    std::array<std::uint32_t, 3> vertex{};  // indices into the vertex points
    std::size_t floor = 0;                  // environment floor index of the samples inside it
};

struct InterpolationErrorOptions {
    int samplesPerTriangle = 4;
    std::uint64_t seed = 1;
    // A pair counts when the direct or the interpolated value reaches this: weaker values are
    // not stored in the bundle anyway (quantization threshold).
    double minRssi = -100.0;
};

struct InterpolationErrorStats {
    std::size_t samples = 0;  // (point, model) pairs compared
    double mean = 0.0;        // of |interpolated − direct|, dB
    double median = 0.0;
    double p95 = 0.0;
    double max = 0.0;
};

// `vertexPredictions` is predictAtPoints(environment, models, vertices). Deterministic: every
// triangle draws its sample points from its own seeded generator, in a fixed order.
InterpolationErrorStats measureInterpolationError(const WifiEnvironment& environment,
                                                  const std::vector<AccessPointModel>& models,
                                                  const std::vector<PredictionPoint>& vertices,
                                                  const std::vector<double>& vertexPredictions,
                                                  const std::vector<InterpolationTriangle>& triangles,
                                                  const InterpolationErrorOptions& options = {});

}  // namespace libfloor
