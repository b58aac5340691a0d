// SPDX-License-Identifier: GPL-3.0-or-later
// The Wi-Fi prediction chunks of format 2.0 (WPMV/WPGV layout version 2, compact rows): written by
// libfloor, read back by MapBundle within the level step; the byte budget's cap per point; format
// 1.1 chunks (layout version 1) still read; damaged rows give a Status naming the point, never a
// crash.
#include "bundle_test_support.hpp"

#include <libfloor/bundle/bundle_writer.hpp>
#include <libfloor/bundle/byte_writer.hpp>
#include <libfloor/bundle/prediction_chunk.hpp>
#include <libfloor_rt/bundle_format.hpp>
#include <libfloor_rt/bundle_records.hpp>
#include <libfloor_rt/map_bundle.hpp>
#include <libfloor_rt/prediction_rows.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>

namespace libfloor {
namespace {

using rt::MapBundle;
using rt::Status;
using testing::AlignedBytes;

struct Chunk {
    std::uint32_t id;
    std::uint32_t version;
    std::vector<std::byte> payload;
};

// The office without the grid, as chunks: the predictions are swapped for the test's own.
const std::vector<Chunk>& officeChunks() {
    static const std::vector<Chunk> chunks = [] {
        const MapBuildResult result = buildMapBundle(testing::officeBuilding());
        if (!result.ok) throw std::runtime_error("the office does not build");
        AlignedBytes aligned(result.bundle);
        rt::BundleReader reader;
        if (reader.open(aligned.span()) != Status::Ok) throw std::runtime_error(reader.detail());
        std::vector<Chunk> out;
        for (const rt::ChunkView& c : reader.chunks()) out.push_back({c.id, c.version, {c.payload.begin(), c.payload.end()}});
        return out;
    }();
    return chunks;
}

struct Opened {
    AlignedBytes bytes;
    MapBundle bundle;
    Status status = Status::Ok;
};

// The office bundle with `payload` as its WPMV chunk of `version`.
std::unique_ptr<Opened> openWith(std::vector<std::byte> payload, std::uint32_t version) {
    BundleWriter writer;
    for (const Chunk& c : officeChunks())
        writer.addChunk(c.id, c.id == rt::kChunkWifiMesh ? version : c.version, c.id == rt::kChunkWifiMesh ? payload : c.payload);
    auto opened = std::make_unique<Opened>(Opened{AlignedBytes(writer.finish("prediction test")), {}, {}});
    opened->status = opened->bundle.open(opened->bytes.span());
    return opened;
}

// Predictions shaped like the office's mesh and access-point table, values from a seeded
// generator: about half the pairs stored, values over the whole int8 range above the threshold
// (so long deltas and escaped values occur).
QuantizedPredictions randomPredictions(std::size_t points, std::size_t models, std::uint64_t seed) {
    std::mt19937_64 random(seed);
    QuantizedPredictions q;
    q.threshold = -100;
    q.pointCount = points;
    q.modelCount = models;
    q.pointStart.push_back(0);
    for (std::size_t p = 0; p < points; ++p) {
        for (std::size_t m = 0; m < models; ++m) {
            const std::uint64_t r = random();
            if (r % 100 < 50 && (p % 7 != 3)) continue;  // every 7th point stores every model
            q.model.push_back(static_cast<std::uint16_t>(m));
            q.rssi.push_back(static_cast<std::int8_t>(-100 + static_cast<int>((r >> 8) % 81)));  // -100 … -20
        }
        q.pointStart.push_back(static_cast<std::uint32_t>(q.rssi.size()));
    }
    return q;
}

class PredictionChunk : public ::testing::Test {
protected:
    void SetUp() override {
        MapBundle bundle;
        AlignedBytes aligned(testing::officeBundle().bundle);
        ASSERT_EQ(bundle.open(aligned.span()), Status::Ok) << bundle.detail();
        points = bundle.navMesh().vertices.size();
        accessPoints = bundle.accessPoints().size();
        ASSERT_GT(points, 100u);
        ASSERT_GT(accessPoints, 0u);
    }
    std::size_t points = 0, accessPoints = 0;
};

TEST_F(PredictionChunk, RoundTripWithinHalfTheLevelStep) {
    const QuantizedPredictions q = randomPredictions(points, accessPoints, 7);
    // The lowest value stored exactly at each step: 15 levels or more above the threshold.
    for (const auto& [step, exactFrom] : {std::pair{kFineStepDb, -85}, std::pair{kCoarseStepDb, -71}}) {
        std::vector<std::byte> payload = predictionsChunk(q, 1.2, step);
        EXPECT_EQ(payload.size(), predictionsChunkBytes(q, step));
        auto opened = openWith(payload, rt::kPredictionLayoutVersion);
        ASSERT_EQ(opened->status, Status::Ok) << opened->bundle.detail();
        const rt::WifiPredictionView& view = opened->bundle.meshPredictions();
        ASSERT_EQ(view.pointCount, points);
        ASSERT_EQ(view.rssi.size(), q.rssi.size());
        EXPECT_EQ(view.stepDb, step);
        EXPECT_FLOAT_EQ(view.height, 1.2f);
        ASSERT_EQ(view.absent.size(), points);
        double worst = 0.0, worstExact = 0.0;
        for (std::size_t p = 0; p < points; ++p) {
            ASSERT_EQ(view.pointStart[p], q.pointStart[p]);
            EXPECT_EQ(view.absentAt(static_cast<std::uint32_t>(p)), q.threshold);
            for (std::uint32_t k = q.pointStart[p]; k < q.pointStart[p + 1]; ++k) {
                ASSERT_EQ(view.accessPoint[k], q.model[k]);
                const double error = std::abs(view.at(static_cast<std::uint32_t>(p), q.model[k]) - q.rssi[k]);
                double& w = q.rssi[k] >= exactFrom ? worstExact : worst;
                w = std::max(w, error);
            }
        }
        EXPECT_LE(worst, step / 2.0) << "step " << step;
        EXPECT_EQ(worst, step == 1 ? 0.0 : 1.0) << "step " << step;  // whole-dBm values: exact at 1 dB, odd ones 1 dB off at 2 dB
        EXPECT_EQ(worstExact, 0.0) << "step " << step;
        // One byte a value, one more for each value stored exactly (the office has 8 access
        // points, so every delta fits its nibble), plus 5 bytes a point (row start, absent
        // value) and the header: format 1.1 takes 3 bytes a value and 4 a point.
        std::size_t rowBytes = 0;
        for (std::int8_t v : q.rssi) rowBytes += v >= exactFrom ? 2 : 1;
        EXPECT_LE(payload.size(), rowBytes + 5 * points + 160) << "step " << step;
        EXPECT_LT(payload.size(), predictionsChunkV1(q, 1.2).size()) << "step " << step;
    }
}

TEST_F(PredictionChunk, ABudgetKeepsEachPointsStrongestValues) {
    const QuantizedPredictions q = randomPredictions(points, accessPoints, 11);
    const std::size_t full = predictionsChunkBytes(q, kCoarseStepDb);
    EXPECT_EQ(capPredictionsPerPoint(q, full, kCoarseStepDb).maxPerPoint, 0u);  // fits: unchanged
    EXPECT_EQ(capPredictionsPerPoint(q, full, kCoarseStepDb).rssi.size(), q.rssi.size());
    QuantizedPredictions none = q;  // the per-point arrays alone
    none.model.clear();
    none.rssi.clear();
    std::fill(none.pointStart.begin(), none.pointStart.end(), 0u);
    const std::size_t frame = predictionsChunkBytes(none, kCoarseStepDb);
    const std::size_t budget = frame + (full - frame) / 3;
    const QuantizedPredictions capped = capPredictionsPerPoint(q, budget, kCoarseStepDb);
    ASSERT_GT(capped.maxPerPoint, 0u);
    EXPECT_LE(predictionsChunkBytes(capped, kCoarseStepDb), budget);
    // One more value a point would not have fitted.
    const QuantizedPredictions larger = capPredictionsPerPoint(q, predictionsChunkBytes(capped, kCoarseStepDb), kCoarseStepDb);
    EXPECT_EQ(larger.maxPerPoint, capped.maxPerPoint);

    auto opened = openWith(predictionsChunk(capped, 1.2, kCoarseStepDb), rt::kPredictionLayoutVersion);
    ASSERT_EQ(opened->status, Status::Ok) << opened->bundle.detail();
    const rt::WifiPredictionView& view = opened->bundle.meshPredictions();
    for (std::size_t p = 0; p < points; ++p) {
        const std::uint32_t stored = q.pointStart[p + 1] - q.pointStart[p];
        const std::uint32_t kept = view.pointStart[p + 1] - view.pointStart[p];
        ASSERT_EQ(kept, std::min<std::size_t>(stored, capped.maxPerPoint)) << "point " << p;
        int weakestKept = 127, strongestDropped = -128;
        long droppedSum = 0, dropped = 0;
        for (std::uint32_t k = q.pointStart[p]; k < q.pointStart[p + 1]; ++k) {
            const auto first = view.accessPoint.begin() + view.pointStart[p];
            const auto last = view.accessPoint.begin() + view.pointStart[p + 1];
            if (std::binary_search(first, last, q.model[k])) {
                weakestKept = std::min<int>(weakestKept, q.rssi[k]);
            } else {
                strongestDropped = std::max<int>(strongestDropped, q.rssi[k]);
                droppedSum += q.rssi[k];
                ++dropped;
            }
        }
        EXPECT_GE(weakestKept, strongestDropped) << "point " << p;
        const double expectedAbsent = dropped > 0 ? std::round(static_cast<double>(droppedSum) / dropped) : q.threshold;
        EXPECT_EQ(view.absentAt(static_cast<std::uint32_t>(p)), expectedAbsent) << "point " << p;
    }
}

TEST_F(PredictionChunk, FormatOneChunksStillRead) {
    const QuantizedPredictions q = randomPredictions(points, accessPoints, 13);
    auto opened = openWith(predictionsChunkV1(q, 1.0), 1);
    ASSERT_EQ(opened->status, Status::Ok) << opened->bundle.detail();
    const rt::WifiPredictionView& view = opened->bundle.meshPredictions();
    EXPECT_EQ(view.stepDb, 0);
    EXPECT_TRUE(view.absent.empty());
    ASSERT_EQ(view.rssi.size(), q.rssi.size());
    for (std::size_t k = 0; k < q.rssi.size(); ++k) ASSERT_EQ(view.rssi[k], q.rssi[k]);
    EXPECT_EQ(view.at(0, 0xFFFF), q.threshold);
}

TEST_F(PredictionChunk, ANewerLayoutIsRefusedByName) {
    auto opened = openWith(predictionsChunk(randomPredictions(points, accessPoints, 1), 1.2, kFineStepDb), rt::kPredictionLayoutVersion + 1);
    EXPECT_EQ(opened->status, Status::VersionTooNew);
    EXPECT_NE(opened->bundle.detail().find("chunk WPMV: layout version 3"), std::string::npos) << opened->bundle.detail();
}

// A version-2 payload from raw parts, for damage the writer never produces.
std::vector<std::byte> rawPayload(std::int8_t threshold, std::uint8_t step, std::uint32_t points, std::uint32_t accessPoints,
                                  const std::vector<std::uint32_t>& rowStart, const std::vector<std::int8_t>& absent,
                                  const std::vector<std::uint8_t>& rows) {
    std::vector<std::pair<std::uint32_t, std::vector<std::byte>>> sections;  // record size, bytes
    ByteWriter header;
    header.put(threshold);
    header.put(step);
    header.put(std::uint16_t{0});
    header.put(points);
    header.put(accessPoints);
    header.put(1.2f);
    for (int i = 0; i < 4; ++i) header.put(std::uint32_t{0});
    ByteWriter starts, absents, bytes;
    for (std::uint32_t s : rowStart) starts.put(s);
    for (std::int8_t a : absent) absents.put(a);
    for (std::uint8_t b : rows) bytes.put(b);
    sections = {{32, header.bytes()}, {4, starts.bytes()}, {1, absents.bytes()}, {1, bytes.bytes()}, {1, {}}};
    ByteWriter out;
    out.put(static_cast<std::uint32_t>(sections.size()));
    out.put(std::uint32_t{0});
    std::uint32_t cursor = 8 + 16 * static_cast<std::uint32_t>(sections.size());
    for (const auto& [size, data] : sections) {
        cursor = (cursor + 7) / 8 * 8;
        out.put(cursor);
        out.put(static_cast<std::uint32_t>(data.size() / size));
        out.put(size);
        out.put(std::uint32_t{0});
        cursor += static_cast<std::uint32_t>(data.size());
    }
    for (const auto& [size, data] : sections) {
        out.alignTo(8);
        out.putBytes(data);
    }
    return out.take();
}

TEST_F(PredictionChunk, DamagedRowsNameThePoint) {
    const auto n = static_cast<std::uint32_t>(points);
    const auto aps = static_cast<std::uint32_t>(accessPoints);
    // Point 5 holds the test's row; every other point is empty.
    auto withRow = [&](const std::vector<std::uint8_t>& row, std::int8_t absent5 = -100, std::uint8_t step = 2) {
        std::vector<std::uint32_t> starts(n + 1, 0);
        for (std::uint32_t p = 6; p <= n; ++p) starts[p] = static_cast<std::uint32_t>(row.size());
        std::vector<std::int8_t> absent(n, -100);
        absent[5] = absent5;
        return rawPayload(-100, step, n, aps, starts, absent, row);
    };
    struct Case {
        const char* name;
        std::vector<std::byte> payload;
        const char* detail;
    };
    const std::uint8_t e = rt::kPredictionEscape;
    const std::vector<Case> cases = {
        // A varint delta of 65535 + 16: past any table.
        {"index out of range", withRow({static_cast<std::uint8_t>(e << 4), 0xFF, 0xFF, 0x03}), "point 5: access point index"},
        {"row ends in a delta", withRow({static_cast<std::uint8_t>(e << 4), 0x80}), "point 5: row ends inside an access-point delta"},
        {"delta of 4 bytes", withRow({static_cast<std::uint8_t>(e << 4), 0x80, 0x80, 0x80, 0x01}), "point 5: access-point delta longer than 3 bytes"},
        {"row ends in a value", withRow({static_cast<std::uint8_t>(e)}), "point 5: row ends inside a value"},
        {"escaped value below the threshold", withRow({static_cast<std::uint8_t>(e), static_cast<std::uint8_t>(-120)}),
         "point 5: access point 0: stored value -120 below the threshold"},
        {"absent below the threshold", withRow({0x00}, -110), "point 5: absent value -110 below the threshold"},
        {"step 0", withRow({0x00}, -100, 0), "level step 0 dB"},
        {"levels above 127 dBm", withRow({0x00}, 120), "point 5: absent value 120 dBm with a step of 2 dB gives levels above 127 dBm"},
        {"rows longer than the last start", rawPayload(-100, 2, n, aps, std::vector<std::uint32_t>(n + 1, 0), std::vector<std::int8_t>(n, -100), {0x00}),
         "not the 1 row bytes stored"},
        {"too few absent values", rawPayload(-100, 2, n, aps, std::vector<std::uint32_t>(n + 1, 0), std::vector<std::int8_t>(n - 1, -100), {}),
         "absent values for"},
        {"wrong point count", rawPayload(-100, 2, n + 1, aps, std::vector<std::uint32_t>(n + 2, 0), std::vector<std::int8_t>(n + 1, -100), {}),
         "the navigation model has"},
    };
    for (const Case& c : cases) {
        auto opened = openWith(c.payload, rt::kPredictionLayoutVersion);
        EXPECT_EQ(opened->status, Status::InconsistentIndices) << c.name;
        EXPECT_NE(opened->bundle.detail().find("chunk WPMV: "), std::string::npos) << c.name << ": " << opened->bundle.detail();
        EXPECT_NE(opened->bundle.detail().find(c.detail), std::string::npos) << c.name << ": " << opened->bundle.detail();
        EXPECT_EQ(opened->bundle.meshPredictions().pointCount, 0u) << c.name;  // a failed open leaves nothing behind
    }
    // Descending row starts.
    std::vector<std::uint32_t> starts(n + 1, 1);
    starts[0] = 0;
    starts[3] = 0;
    auto opened = openWith(rawPayload(-100, 2, n, aps, starts, std::vector<std::int8_t>(n, -100), {0x00}), rt::kPredictionLayoutVersion);
    EXPECT_EQ(opened->status, Status::InconsistentIndices);
    EXPECT_NE(opened->bundle.detail().find("rowStart not monotone at point 2"), std::string::npos) << opened->bundle.detail();
}

TEST_F(PredictionChunk, EveryTruncationAndByteFlipOfTheRowsIsSafe) {
    // Rows cut short or with a byte changed: either a clean open or a Status, never a crash
    // (the sanitizer builds and the fuzz target check the reads).
    const QuantizedPredictions q = randomPredictions(points, accessPoints, 3);
    const std::vector<std::byte> good = predictionsChunk(q, 1.2, kCoarseStepDb);
    std::mt19937_64 random(5);
    int refused = 0;
    for (int i = 0; i < 300; ++i) {
        std::vector<std::byte> bad = good;
        const std::size_t at = static_cast<std::size_t>(random() % bad.size());
        bad[at] = static_cast<std::byte>(random() & 0xFFu);
        auto opened = openWith(bad, rt::kPredictionLayoutVersion);
        if (opened->status != Status::Ok) {
            ++refused;
            EXPECT_FALSE(opened->bundle.detail().empty());
        }
    }
    EXPECT_GT(refused, 0);
    for (std::size_t cut : {std::size_t{0}, std::size_t{8}, good.size() / 2, good.size() - 1}) {
        auto opened = openWith({good.begin(), good.begin() + static_cast<std::ptrdiff_t>(cut)}, rt::kPredictionLayoutVersion);
        EXPECT_NE(opened->status, Status::Ok) << "cut at " << cut;
    }
}

std::size_t chunkBytes(const MapBuildResult& result, const char* id) {
    for (const MapBuildChunkSize& c : result.chunks)
        if (c.id == id) return c.bytes;
    return 0;
}

TEST(PredictionBudget, TheBuildKeepsThePredictionsWithinTheBudgetAndSaysSo) {
    const MapBuildResult full = buildMapBundle(testing::officeBuilding(), MapBuildOptions{.predictionBudgetBytes = 0});
    ASSERT_TRUE(full.ok);
    EXPECT_EQ(full.counts.meshMaxPerPoint, 0u);
    EXPECT_EQ(full.counts.meshPredictions, full.counts.meshPredictionsAboveThreshold);
    const std::size_t budget = chunkBytes(full, "WPMV") / 2;
    const MapBuildResult capped = buildMapBundle(testing::officeBuilding(), MapBuildOptions{.predictionBudgetBytes = budget});
    ASSERT_TRUE(capped.ok);
    EXPECT_LE(chunkBytes(capped, "WPMV"), budget);
    EXPECT_GT(capped.counts.meshMaxPerPoint, 0u);
    EXPECT_LT(capped.counts.meshPredictions, full.counts.meshPredictions);
    EXPECT_EQ(capped.counts.meshPredictionsAboveThreshold, full.counts.meshPredictions);
    const Diagnostic* note = nullptr;
    for (const Diagnostic& d : capped.diagnostics)
        if (d.code == "wifi-predictions-capped") note = &d;
    ASSERT_NE(note, nullptr);
    EXPECT_EQ(note->severity, Severity::Info);
    EXPECT_NE(note->message.find("keeps its " + std::to_string(capped.counts.meshMaxPerPoint) + " strongest"), std::string::npos)
        << note->message;
    AlignedBytes bytes(capped.bundle);
    MapBundle bundle;
    ASSERT_EQ(bundle.open(bytes.span()), Status::Ok) << bundle.detail();
    EXPECT_EQ(bundle.meshPredictions().rssi.size(), capped.counts.meshPredictions);
    const auto& params = bundle.metadata().buildParameters;
    EXPECT_NE(std::find(params.begin(), params.end(), std::pair<std::string, std::string>{"prediction-budget", std::to_string(budget)}),
              params.end());
    // The grid is off by default: the mesh carries what the mesh filter needs.
    EXPECT_FALSE(bundle.hasNavGrid());
    EXPECT_EQ(bundle.container().find(rt::kChunkWifiGrid), nullptr);
}

}  // namespace
}  // namespace libfloor
