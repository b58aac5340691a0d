// SPDX-License-Identifier: GPL-3.0-or-later
#include <libfloor/bundle/prediction_chunk.hpp>

#include "sectioned_payload_writer.hpp"

#include <libfloor_rt/bundle_records.hpp>
#include <libfloor_rt/prediction_rows.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

namespace libfloor {

namespace {

std::size_t align8(std::size_t n) { return (n + 7) / 8 * 8; }

int highestBase(int stepDb) { return 127 - static_cast<int>(rt::kPredictionShortLevels - 1) * stepDb; }

// The version-2 payload around its rows: section table (4 sections and the strings), header,
// row starts and absent values, each section 8-byte aligned (SectionedPayloadWriter::finish).
std::size_t payloadBytes(std::size_t points, std::size_t rowBytes) {
    const std::size_t table = align8(8 + 5 * sizeof(rt::SectionEntry));
    const std::size_t header = align8(table + sizeof(rt::PredictionRowsHeaderRecord));
    const std::size_t starts = align8(header + 4 * (points + 1));
    const std::size_t absent = align8(starts + points);
    return align8(absent + rowBytes);
}

void checkShape(const QuantizedPredictions& q, int stepDb) {
    if (q.pointStart.size() != q.pointCount + 1 || q.model.size() != q.rssi.size() || q.pointStart.back() != q.rssi.size() ||
        (!q.absent.empty() && q.absent.size() != q.pointCount))
        throw std::invalid_argument("predictions: " + std::to_string(q.pointStart.size()) + " point starts, " +
                                    std::to_string(q.model.size()) + " indices, " + std::to_string(q.rssi.size()) +
                                    " values and " + std::to_string(q.absent.size()) + " absent values for " +
                                    std::to_string(q.pointCount) + " points do not match");
    if (stepDb < 1 || stepDb > 16 || q.threshold > highestBase(stepDb))
        throw std::invalid_argument("prediction step " + std::to_string(stepDb) + " dB with threshold " +
                                    std::to_string(q.threshold) + " dBm gives levels outside the int8 range");
}

// The levels' base at point p: its absent value, held where the levels stay within int8.
int levelBase(const QuantizedPredictions& q, std::size_t p, int stepDb) {
    return q.absent.empty() ? q.threshold : std::min<int>(q.absent[p], highestBase(stepDb));
}

// The absent value of a point that keeps the values of rank below `keep`: the rounded mean of
// the others, the threshold when it keeps all. Never above the weakest value kept.
std::int8_t absentValue(const QuantizedPredictions& q, const std::vector<std::uint16_t>& rank, std::size_t p, std::size_t keep) {
    long dropped = 0, sum = 0;
    for (std::uint32_t k = q.pointStart[p]; k < q.pointStart[p + 1]; ++k)
        if (rank[k] >= keep) ++dropped, sum += q.rssi[k];
    if (dropped == 0) return q.threshold;
    const long mean = std::lround(static_cast<double>(sum) / static_cast<double>(dropped));
    return static_cast<std::int8_t>(std::clamp<long>(mean, q.threshold, 127));
}

// Row bytes of the values whose rank at their point is below `keep` (all of them without ranks),
// with the absent values that keeping gives.
std::size_t rowBytes(const QuantizedPredictions& q, const std::vector<std::uint16_t>* rank, std::size_t keep, int stepDb) {
    std::size_t bytes = 0;
    for (std::size_t p = 0; p < q.pointCount; ++p) {
        const int base = rank == nullptr ? levelBase(q, p, stepDb) : std::min<int>(absentValue(q, *rank, p, keep), highestBase(stepDb));
        std::int64_t previous = -1;
        for (std::uint32_t k = q.pointStart[p]; k < q.pointStart[p + 1]; ++k) {
            if (rank != nullptr && (*rank)[k] >= keep) continue;
            bytes += rt::predictionValueBytes(static_cast<std::uint32_t>(q.model[k] - previous),
                                              rt::predictionLevel(q.rssi[k], base, stepDb));
            previous = q.model[k];
        }
    }
    return bytes;
}

}  // namespace

std::size_t predictionsChunkBytes(const QuantizedPredictions& predictions, int stepDb) {
    checkShape(predictions, stepDb);
    return payloadBytes(predictions.pointCount, rowBytes(predictions, nullptr, 0, stepDb));
}

std::vector<std::byte> predictionsChunk(const QuantizedPredictions& predictions, double height, int stepDb) {
    checkShape(predictions, stepDb);
    const QuantizedPredictions& q = predictions;
    SectionedPayloadWriter payload;
    ByteWriter header;
    header.put(q.threshold);
    header.put(static_cast<std::uint8_t>(stepDb));
    header.put(std::uint16_t{0});
    header.put(static_cast<std::uint32_t>(q.pointCount));
    header.put(static_cast<std::uint32_t>(q.modelCount));
    header.put(static_cast<float>(height));
    header.put(static_cast<std::uint32_t>(q.maxPerPoint));
    for (int i = 0; i < 3; ++i) header.put(std::uint32_t{0});
    payload.addSection(1, sizeof(rt::PredictionRowsHeaderRecord), header);

    std::vector<std::uint8_t> rows;
    rows.reserve(q.rssi.size() + q.rssi.size() / 4);
    ByteWriter starts;
    for (std::size_t p = 0; p < q.pointCount; ++p) {
        starts.put(static_cast<std::uint32_t>(rows.size()));
        const int base = levelBase(q, p, stepDb);
        std::int64_t previous = -1;
        for (std::uint32_t k = q.pointStart[p]; k < q.pointStart[p + 1]; ++k) {
            if (q.rssi[k] < q.threshold || q.model[k] <= previous || q.model[k] >= q.modelCount)
                throw std::invalid_argument("predictions: point " + std::to_string(p) + ": value " + std::to_string(q.rssi[k]) +
                                            " of model " + std::to_string(q.model[k]) +
                                            " is below the threshold, out of order or out of range");
            rt::appendPredictionValue(rows, static_cast<std::uint32_t>(q.model[k] - previous),
                                      rt::predictionLevel(q.rssi[k], base, stepDb), q.rssi[k]);
            previous = q.model[k];
        }
    }
    if (rows.size() > 0xFFFFFFFFu) throw std::invalid_argument("predictions: more than 4 GiB of rows");
    starts.put(static_cast<std::uint32_t>(rows.size()));
    payload.addSection(static_cast<std::uint32_t>(q.pointCount + 1), sizeof(std::uint32_t), starts);
    ByteWriter absent;
    for (std::size_t p = 0; p < q.pointCount; ++p) absent.put(static_cast<std::int8_t>(levelBase(q, p, stepDb)));
    payload.addSection(static_cast<std::uint32_t>(q.pointCount), sizeof(std::int8_t), absent);
    ByteWriter rowBytesOut;
    for (std::uint8_t b : rows) rowBytesOut.put(b);
    payload.addSection(static_cast<std::uint32_t>(rows.size()), sizeof(std::uint8_t), rowBytesOut);
    return payload.finish();
}

std::vector<std::byte> predictionsChunkV1(const QuantizedPredictions& predictions, double height) {
    checkShape(predictions, kFineStepDb);
    SectionedPayloadWriter payload;
    ByteWriter header;
    header.put(predictions.threshold);
    for (int i = 0; i < 3; ++i) header.put(std::uint8_t{0});
    header.put(static_cast<std::uint32_t>(predictions.pointCount));
    header.put(static_cast<std::uint32_t>(predictions.modelCount));
    header.put(static_cast<float>(height));
    payload.addSection(1, sizeof(rt::PredictionHeaderRecord), header);
    ByteWriter starts;
    for (std::uint32_t s : predictions.pointStart) starts.put(s);
    payload.addSection(static_cast<std::uint32_t>(predictions.pointStart.size()), sizeof(std::uint32_t), starts);
    ByteWriter models;
    for (std::uint16_t m : predictions.model) models.put(m);
    payload.addSection(static_cast<std::uint32_t>(predictions.model.size()), sizeof(std::uint16_t), models);
    ByteWriter rssi;
    for (std::int8_t r : predictions.rssi) rssi.put(r);
    payload.addSection(static_cast<std::uint32_t>(predictions.rssi.size()), sizeof(std::int8_t), rssi);
    return payload.finish();
}

QuantizedPredictions capPredictionsPerPoint(const QuantizedPredictions& predictions, std::size_t budgetBytes, int stepDb) {
    checkShape(predictions, stepDb);
    const QuantizedPredictions& q = predictions;
    if (budgetBytes == 0 || predictionsChunkBytes(q, stepDb) <= budgetBytes) return q;

    // Rank of every value at its point: 0 the strongest, ties to the lower model index.
    std::vector<std::uint16_t> rank(q.rssi.size());
    std::size_t longest = 0;
    std::vector<std::uint32_t> order;
    for (std::size_t p = 0; p < q.pointCount; ++p) {
        const std::uint32_t first = q.pointStart[p], last = q.pointStart[p + 1];
        order.resize(last - first);
        std::iota(order.begin(), order.end(), first);
        std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
            return q.rssi[a] != q.rssi[b] ? q.rssi[a] > q.rssi[b] : q.model[a] < q.model[b];
        });
        for (std::size_t r = 0; r < order.size(); ++r) rank[order[r]] = static_cast<std::uint16_t>(r);
        longest = std::max(longest, order.size());
    }
    // The largest K within the budget (at least one value a point, so no point loses all).
    std::size_t low = 1, high = longest;
    while (low < high) {
        const std::size_t mid = low + (high - low + 1) / 2;
        if (payloadBytes(q.pointCount, rowBytes(q, &rank, mid, stepDb)) <= budgetBytes) low = mid;
        else high = mid - 1;
    }
    const std::size_t keep = low;

    QuantizedPredictions capped;
    capped.threshold = q.threshold;
    capped.pointCount = q.pointCount;
    capped.modelCount = q.modelCount;
    capped.maxPerPoint = keep;
    capped.pointStart.reserve(q.pointCount + 1);
    capped.pointStart.push_back(0);
    capped.absent.reserve(q.pointCount);
    for (std::size_t p = 0; p < q.pointCount; ++p) {
        for (std::uint32_t k = q.pointStart[p]; k < q.pointStart[p + 1]; ++k) {
            if (rank[k] >= keep) continue;
            capped.model.push_back(q.model[k]);
            capped.rssi.push_back(q.rssi[k]);
        }
        capped.pointStart.push_back(static_cast<std::uint32_t>(capped.rssi.size()));
        capped.absent.push_back(absentValue(q, rank, p, keep));
    }
    return capped;
}

BudgetedPredictions fitPredictionsToBudget(QuantizedPredictions predictions, std::size_t budgetBytes) {
    if (budgetBytes == 0 || predictionsChunkBytes(predictions, kFineStepDb) <= budgetBytes) return {std::move(predictions), kFineStepDb};
    return {capPredictionsPerPoint(predictions, budgetBytes, kCoarseStepDb), kCoarseStepDb};
}

std::vector<std::size_t> predictionBytesPerAccessPoint(const rt::WifiPredictionView& predictions) {
    const rt::WifiPredictionView& v = predictions;
    std::vector<std::size_t> bytes(v.accessPointCount, 0);
    for (std::size_t p = 0; p < v.pointCount && p + 1 < v.pointStart.size(); ++p) {
        std::int64_t previous = -1;
        for (std::uint32_t k = v.pointStart[p]; k < v.pointStart[p + 1] && k < v.accessPoint.size(); ++k) {
            const std::uint16_t ap = v.accessPoint[k];
            if (ap >= bytes.size()) continue;
            bytes[ap] += v.stepDb == 0 ? sizeof(std::uint16_t) + sizeof(std::int8_t)
                                       : rt::predictionValueBytes(static_cast<std::uint32_t>(ap - previous),
                                                                  rt::predictionLevel(v.rssi[k], static_cast<int>(v.absentAt(static_cast<std::uint32_t>(p))), v.stepDb));
            previous = ap;
        }
    }
    return bytes;
}

}  // namespace libfloor
