// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Predictions precomputed at fixed points for the bundle (thesis 5.4): the runtime then looks
// values up instead of counting walls on the phone.
//
// Quantization: a prediction v ≥ threshold is stored as q = round(v) clamped to [threshold,
// 127] in an int8 (dBm); weaker ones (and points where a model has no parameter set) are not
// stored and read back as the threshold, chosen near receiver sensitivity (thesis L9471–9476).
// Error bound of dequantize(quantize(v)): |error| ≤ 0.5 dB for threshold − 0.5 ≤ v ≤ 127.5;
// below that the value reads back as the threshold (error threshold − v, by design).

#include <libfloor/wifi/propagation_model.hpp>
#include <libfloor/wifi/wifi_environment.hpp>
#include <libfloor/work_progress.hpp>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace libfloor {

struct PredictionPoint {
    std::size_t floor = 0;  // environment floor index (selects regional parameter sets)
    Vec3 position;          // absolute
};

// Row-major points × models, in dBm; NaN where a model has no parameter set for the point's
// floor. Parallel over points; every value depends only on its point and model. A stop requested
// through `progress` ends every worker at its next run of 64 points and throws WorkCancelled;
// nothing is reported from the workers.
std::vector<double> predictAtPoints(const WifiEnvironment& environment, const std::vector<AccessPointModel>& models,
                                    const std::vector<PredictionPoint>& points, const WorkProgress& progress = {});

struct QuantizedPredictions {
    std::int8_t threshold = -100;
    std::size_t pointCount = 0;
    std::size_t modelCount = 0;
    std::vector<std::uint32_t> pointStart;  // pointCount + 1 offsets into model/rssi
    std::vector<std::uint16_t> model;       // ascending per point
    std::vector<std::int8_t> rssi;
    // Per point, what a model not stored there reads as; empty: the threshold everywhere. Set
    // when only each point's strongest values are kept (capPredictionsPerPoint, libfloor/bundle).
    std::vector<std::int8_t> absent;
    std::size_t maxPerPoint = 0;            // that cap; 0: every value ≥ threshold is stored
};

// Throws std::invalid_argument when the threshold is outside [−128, 127], there are more than
// 65 535 models, or the sizes do not match.
QuantizedPredictions quantizePredictions(const std::vector<double>& predictions, std::size_t pointCount,
                                         std::size_t modelCount, int threshold);
// Dense again, row-major; values not stored read as the point's absent value (the threshold).
std::vector<double> dequantizePredictions(const QuantizedPredictions& quantized);

}  // namespace libfloor
