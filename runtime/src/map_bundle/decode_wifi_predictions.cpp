// SPDX-License-Identifier: Apache-2.0
#include "map_bundle/chunk_decoders.hpp"

#include <algorithm>

namespace libfloor::rt {

double WifiPredictionView::at(std::uint32_t p, std::uint32_t ap) const noexcept {
    if (p >= pointCount || std::size_t{p} + 1 >= pointStart.size()) return threshold;
    const auto first = accessPoint.begin() + pointStart[p];
    const auto last = accessPoint.begin() + pointStart[p + 1];
    const auto found = std::lower_bound(first, last, ap);
    if (found == last || *found != ap) return threshold;
    return rssi[static_cast<std::size_t>(found - accessPoint.begin())];
}

double WifiPredictionView::sigmaAt(std::uint32_t p) const noexcept {
    if (p >= sigma.size()) return 0.0;
    return static_cast<double>(sigma[p]) * sigmaStep;
}

namespace detail {

DecodeResult decodePredictions(std::span<const std::byte> payload, std::uint32_t pointCount, std::uint32_t accessPointCount,
                               WifiPredictionView& out) {
    auto bad = [](const std::string& what) { return decodeFailure(Status::InconsistentIndices, what); };
    SectionedPayload p;
    if (auto r = p.open(payload, 4); !r.ok()) return r;
    std::vector<PredictionHeaderRecord> header;
    WifiPredictionView view;
    if (auto r = p.records(0, "prediction header", header); !r.ok()) return r;
    if (auto r = p.inPlace(1, "point starts", view.pointStart); !r.ok()) return r;
    if (auto r = p.inPlace(2, "access point indices", view.accessPoint); !r.ok()) return r;
    if (auto r = p.inPlace(3, "rssi values", view.rssi); !r.ok()) return r;
    if (header.size() != 1) return bad(std::to_string(header.size()) + " prediction header records, expected 1");
    const PredictionHeaderRecord& h = header.front();
    view.threshold = h.threshold;
    view.pointCount = h.pointCount;
    view.accessPointCount = h.accessPointCount;
    view.height = h.height;
    if (!std::isfinite(h.height)) return bad("prediction height is not finite");
    if (h.pointCount != pointCount)
        return bad("predictions for " + std::to_string(h.pointCount) + " points, the navigation model has " + std::to_string(pointCount));
    if (h.accessPointCount != accessPointCount)
        return bad("predictions for " + std::to_string(h.accessPointCount) + " access points, the table has " +
                   std::to_string(accessPointCount));
    if (view.pointStart.size() != std::size_t{h.pointCount} + 1)
        return bad(std::to_string(view.pointStart.size()) + " point starts for " + std::to_string(h.pointCount) + " points");
    if (view.accessPoint.size() != view.rssi.size())
        return bad(std::to_string(view.accessPoint.size()) + " access point indices but " + std::to_string(view.rssi.size()) +
                   " rssi values");
    if (view.pointStart.front() != 0) return bad("pointStart[0] is " + std::to_string(view.pointStart.front()) + ", not 0");
    if (view.pointStart.back() != view.rssi.size())
        return bad("pointStart[" + std::to_string(h.pointCount) + "] is " + std::to_string(view.pointStart.back()) + ", not the " +
                   std::to_string(view.rssi.size()) + " values stored");
    for (std::uint32_t i = 0; i < h.pointCount; ++i) {
        const std::uint32_t begin = view.pointStart[i];
        const std::uint32_t end = view.pointStart[i + 1];
        if (end < begin) return bad("pointStart not monotone at point " + std::to_string(i));
        if (end - begin > accessPointCount) return bad("point " + std::to_string(i) + " stores more values than there are access points");
        for (std::uint32_t k = begin; k < end; ++k) {
            if (view.accessPoint[k] >= accessPointCount)
                return bad("point " + std::to_string(i) + ": access point index " + std::to_string(view.accessPoint[k]) +
                           " >= access point count " + std::to_string(accessPointCount));
            if (k > begin && view.accessPoint[k] <= view.accessPoint[k - 1])
                return bad("point " + std::to_string(i) + ": access point indices do not ascend");
            if (view.rssi[k] < h.threshold)
                return bad("point " + std::to_string(i) + ": stored value " + std::to_string(view.rssi[k]) + " below the threshold");
        }
    }
    out = view;
    return {};
}

DecodeResult decodePredictionSigma(std::span<const std::byte> payload, WifiPredictionView& predictions) {
    auto bad = [](const std::string& what) { return decodeFailure(Status::InconsistentIndices, what); };
    SectionedPayload p;
    if (auto r = p.open(payload, 2); !r.ok()) return r;
    std::vector<WifiSigmaHeaderRecord> header;
    std::span<const std::uint8_t> codes;
    if (auto r = p.records(0, "sigma header", header); !r.ok()) return r;
    if (auto r = p.inPlace(1, "sigma codes", codes); !r.ok()) return r;
    if (header.size() != 1) return bad(std::to_string(header.size()) + " sigma header records, expected 1");
    const WifiSigmaHeaderRecord& h = header.front();
    if (!(std::isfinite(h.stepDb) && h.stepDb > 0.0f)) return bad("sigma step is not a positive number of dB");
    if (h.pointCount != predictions.pointCount)
        return bad("sigma for " + std::to_string(h.pointCount) + " points, the predictions have " +
                   std::to_string(predictions.pointCount));
    if (codes.size() != h.pointCount)
        return bad(std::to_string(codes.size()) + " sigma codes for " + std::to_string(h.pointCount) + " points");
    for (std::size_t i = 0; i < codes.size(); ++i)
        if (codes[i] == 0) return bad("point " + std::to_string(i) + ": sigma code 0 (a sigma of 0 dB)");
    predictions.sigma = codes;
    predictions.sigmaStep = h.stepDb;
    return {};
}

}  // namespace detail
}  // namespace libfloor::rt
