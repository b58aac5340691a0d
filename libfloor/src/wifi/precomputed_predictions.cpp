// SPDX-License-Identifier: GPL-3.0-or-later
#include <libfloor/wifi/precomputed_predictions.hpp>

#include "parallel_for.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace libfloor {

std::vector<double> predictAtPoints(const WifiEnvironment& environment, const std::vector<AccessPointModel>& models,
                                    const std::vector<PredictionPoint>& points, const WorkProgress& progress) {
    std::vector<double> out(points.size() * models.size(), std::numeric_limits<double>::quiet_NaN());
    detail::parallelFor(0, points.size(), 64, [&](std::size_t rangeBegin, std::size_t rangeEnd) {
        progress.throwIfStopped();
        for (std::size_t p = rangeBegin; p != rangeEnd; ++p) {
            for (std::size_t m = 0; m < models.size(); ++m) {
                if (auto v = predictRssi(environment, models[m], points[p].floor, points[p].position)) {
                    out[p * models.size() + m] = *v;
                }
            }
        }
    });
    return out;
}

QuantizedPredictions quantizePredictions(const std::vector<double>& predictions, std::size_t pointCount,
                                         std::size_t modelCount, int threshold) {
    if (threshold < -128 || threshold > 127) {
        throw std::invalid_argument("quantization threshold " + std::to_string(threshold) +
                                    " dBm is outside the int8 range [-128, 127]");
    }
    if (modelCount > 65535) {
        throw std::invalid_argument("at most 65535 access-point models can be quantized, got " + std::to_string(modelCount));
    }
    if (predictions.size() != pointCount * modelCount) {
        throw std::invalid_argument("prediction count " + std::to_string(predictions.size()) + " is not points (" +
                                    std::to_string(pointCount) + ") x models (" + std::to_string(modelCount) + ")");
    }
    QuantizedPredictions q;
    q.threshold = static_cast<std::int8_t>(threshold);
    q.pointCount = pointCount;
    q.modelCount = modelCount;
    q.pointStart.reserve(pointCount + 1);
    q.pointStart.push_back(0);
    for (std::size_t p = 0; p < pointCount; ++p) {
        for (std::size_t m = 0; m < modelCount; ++m) {
            const double v = predictions[p * modelCount + m];
            if (!(v >= threshold)) continue;  // also drops NaN
            const long rounded = std::lround(std::min(v, 127.0));
            q.model.push_back(static_cast<std::uint16_t>(m));
            q.rssi.push_back(static_cast<std::int8_t>(std::max<long>(rounded, threshold)));
        }
        q.pointStart.push_back(static_cast<std::uint32_t>(q.model.size()));
    }
    return q;
}

std::vector<double> dequantizePredictions(const QuantizedPredictions& quantized) {
    std::vector<double> out(quantized.pointCount * quantized.modelCount, static_cast<double>(quantized.threshold));
    for (std::size_t p = 0; p < quantized.pointCount && p + 1 < quantized.pointStart.size(); ++p) {
        if (p < quantized.absent.size())
            std::fill_n(out.begin() + static_cast<std::ptrdiff_t>(p * quantized.modelCount), quantized.modelCount,
                        static_cast<double>(quantized.absent[p]));
        for (std::uint32_t i = quantized.pointStart[p]; i < quantized.pointStart[p + 1]; ++i) {
            out[p * quantized.modelCount + quantized.model[i]] = static_cast<double>(quantized.rssi[i]);
        }
    }
    return out;
}

}  // namespace libfloor
