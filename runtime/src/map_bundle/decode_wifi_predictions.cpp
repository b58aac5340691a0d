// SPDX-License-Identifier: Apache-2.0
#include "map_bundle/chunk_decoders.hpp"

#include <libfloor_rt/prediction_rows.hpp>

#include <algorithm>

namespace libfloor::rt {

double WifiPredictionView::at(std::uint32_t p, std::uint32_t ap) const noexcept {
    if (p >= pointCount || std::size_t{p} + 1 >= pointStart.size()) return threshold;
    const auto first = accessPoint.begin() + pointStart[p];
    const auto last = accessPoint.begin() + pointStart[p + 1];
    const auto found = std::lower_bound(first, last, ap);
    if (found == last || *found != ap) return absentAt(p);
    return rssi[static_cast<std::size_t>(found - accessPoint.begin())];
}

double WifiPredictionView::sigmaAt(std::uint32_t p) const noexcept {
    if (p >= sigma.size()) return 0.0;
    return static_cast<double>(sigma[p]) * sigmaStep;
}

namespace detail {

namespace {

DecodeResult decodePredictionsV1(std::span<const std::byte> payload, std::uint32_t pointCount, std::uint32_t accessPointCount,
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

// The arrays a version-2 payload decodes into; the view's `storage` keeps them alive.
struct DecodedPredictions {
    std::vector<std::uint32_t> pointStart;
    std::vector<std::uint16_t> accessPoint;
    std::vector<std::int8_t> rssi;
};

DecodeResult decodePredictionsV2(std::span<const std::byte> payload, std::uint32_t pointCount, std::uint32_t accessPointCount,
                                 WifiPredictionView& out) {
    auto bad = [](const std::string& what) { return decodeFailure(Status::InconsistentIndices, what); };
    SectionedPayload p;
    if (auto r = p.open(payload, 4); !r.ok()) return r;
    std::vector<PredictionRowsHeaderRecord> header;
    std::span<const std::uint32_t> rowStart;
    std::span<const std::int8_t> absent;
    std::span<const std::uint8_t> rows;
    if (auto r = p.records(0, "prediction header", header); !r.ok()) return r;
    if (auto r = p.inPlace(1, "row starts", rowStart); !r.ok()) return r;
    if (auto r = p.inPlace(2, "absent values", absent); !r.ok()) return r;
    if (auto r = p.inPlace(3, "rows", rows); !r.ok()) return r;
    if (header.size() != 1) return bad(std::to_string(header.size()) + " prediction header records, expected 1");
    const PredictionRowsHeaderRecord& h = header.front();
    if (!std::isfinite(h.height)) return bad("prediction height is not finite");
    if (h.stepDb < 1 || h.stepDb > 16) return bad("level step " + std::to_string(h.stepDb) + " dB is outside 1 to 16");
    if (h.pointCount != pointCount)
        return bad("predictions for " + std::to_string(h.pointCount) + " points, the navigation model has " + std::to_string(pointCount));
    if (h.accessPointCount != accessPointCount)
        return bad("predictions for " + std::to_string(h.accessPointCount) + " access points, the table has " +
                   std::to_string(accessPointCount));
    if (rowStart.size() != std::size_t{pointCount} + 1)
        return bad(std::to_string(rowStart.size()) + " row starts for " + std::to_string(pointCount) + " points");
    if (absent.size() != pointCount)
        return bad(std::to_string(absent.size()) + " absent values for " + std::to_string(pointCount) + " points");
    if (rowStart.front() != 0) return bad("rowStart[0] is " + std::to_string(rowStart.front()) + ", not 0");
    if (rowStart.back() != rows.size())
        return bad("rowStart[" + std::to_string(pointCount) + "] is " + std::to_string(rowStart.back()) + ", not the " +
                   std::to_string(rows.size()) + " row bytes stored");
    const int threshold = h.threshold;
    const int step = h.stepDb;
    const int highestBase = 127 - static_cast<int>(kPredictionShortLevels - 1) * step;

    // Every value takes at least one byte, so the decoded arrays stay within 3 bytes per row byte.
    auto decoded = std::make_shared<DecodedPredictions>();
    decoded->pointStart.reserve(std::size_t{pointCount} + 1);
    decoded->pointStart.push_back(0);
    decoded->accessPoint.reserve(rows.size());
    decoded->rssi.reserve(rows.size());
    for (std::uint32_t i = 0; i < pointCount; ++i) {
        const std::uint32_t begin = rowStart[i];
        const std::uint32_t end = rowStart[i + 1];
        if (end < begin) return bad("rowStart not monotone at point " + std::to_string(i));
        if (absent[i] < threshold)
            return bad("point " + std::to_string(i) + ": absent value " + std::to_string(absent[i]) + " below the threshold");
        if (absent[i] > highestBase)
            return bad("point " + std::to_string(i) + ": absent value " + std::to_string(absent[i]) + " dBm with a step of " +
                       std::to_string(step) + " dB gives levels above 127 dBm");
        const int base = absent[i];
        auto where = [i] { return "point " + std::to_string(i); };  // built only for a message
        std::uint32_t k = begin;
        std::uint32_t index = 0;  // the next access point index a delta of 1 gives
        while (k < end) {
            const unsigned byte = rows[k++];
            std::uint32_t delta = (byte >> 4) + 1;
            if ((byte >> 4) == kPredictionEscape) {
                std::uint32_t rest = 0;
                std::size_t n = 0;
                for (;;) {
                    if (k >= end) return bad(where() + ": row ends inside an access-point delta");
                    if (n == kPredictionMaxVarintBytes) return bad(where() + ": access-point delta longer than 3 bytes");
                    const unsigned b = rows[k++];
                    rest |= static_cast<std::uint32_t>(b & 0x7Fu) << (7 * n++);
                    if ((b & 0x80u) == 0) break;
                }
                delta = rest + kPredictionShortDeltas + 1;
            }
            const std::uint64_t ap = std::uint64_t{index} + delta - 1;
            if (ap >= accessPointCount)
                return bad(where() + ": access point index " + std::to_string(ap) + " >= access point count " +
                           std::to_string(accessPointCount));
            index = static_cast<std::uint32_t>(ap) + 1;
            int value = 0;
            if ((byte & 0x0Fu) == kPredictionEscape) {
                if (k >= end) return bad(where() + ": row ends inside a value");
                value = static_cast<std::int8_t>(rows[k++]);
                if (value < threshold)
                    return bad(where() + ": access point " + std::to_string(ap) + ": stored value " + std::to_string(value) +
                               " below the threshold");
            } else {
                value = base + static_cast<int>(byte & 0x0Fu) * step;
            }
            decoded->accessPoint.push_back(static_cast<std::uint16_t>(ap));
            decoded->rssi.push_back(static_cast<std::int8_t>(value));
        }
        decoded->pointStart.push_back(static_cast<std::uint32_t>(decoded->rssi.size()));
    }
    WifiPredictionView view;
    view.threshold = h.threshold;
    view.pointCount = pointCount;
    view.accessPointCount = accessPointCount;
    view.height = h.height;
    view.pointStart = decoded->pointStart;
    view.accessPoint = decoded->accessPoint;
    view.rssi = decoded->rssi;
    view.absent = absent;
    view.stepDb = h.stepDb;
    view.storage = std::move(decoded);
    out = std::move(view);
    return {};
}

}  // namespace

DecodeResult decodePredictions(std::span<const std::byte> payload, std::uint32_t layoutVersion, std::uint32_t pointCount,
                               std::uint32_t accessPointCount, WifiPredictionView& out) {
    if (layoutVersion <= 1) return decodePredictionsV1(payload, pointCount, accessPointCount, out);
    return decodePredictionsV2(payload, pointCount, accessPointCount, out);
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
