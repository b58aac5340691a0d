// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The WPMV/WPGV payloads (docs/bundle-format.md, "Wi-Fi predictions"). Layout version 2 codes
// each point's values in compact rows (libfloor_rt/prediction_rows.hpp): about one byte a value
// instead of three. When even that exceeds the chunk's byte budget, every point keeps only its
// strongest values, the same number K at every point, the largest K that fits; an access point
// left out at a point reads there as the mean of the values left out.

#include <libfloor/wifi/precomputed_predictions.hpp>

#include <libfloor_rt/map_bundle.hpp>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace libfloor {

// Level steps of layout version 2. The fine step keeps every value within 0.5 dB of its whole
// dBm and is used whenever the chunk fits its budget with it; the coarse one (within 1 dB, still
// far below the models' own error of several dB) reaches twice as far above the base before a
// value needs its own byte, so more values fit before points must be capped. On the office's
// simulated walk (test_map_build_empiric) the coarse step cost the localizer accuracy that the
// fine one does not.
inline constexpr int kFineStepDb = 1;
inline constexpr int kCoarseStepDb = 2;

// The layout-version-2 payload. Throws std::invalid_argument when the sizes do not match or a
// step outside 1 … 16 dB would give levels above 127 dBm.
std::vector<std::byte> predictionsChunk(const QuantizedPredictions& predictions, double height, int stepDb);
// Its exact size in bytes, without building it.
std::size_t predictionsChunkBytes(const QuantizedPredictions& predictions, int stepDb);

// The layout-version-1 payload of format 1.x bundles (three bytes a value, viewed in place):
// for the readers' compatibility tests and the old-against-new figures of bench_bundle.
std::vector<std::byte> predictionsChunkV1(const QuantizedPredictions& predictions, double height);

// `predictions` with only each point's K strongest values (ties: the lower index), K the largest
// that keeps predictionsChunkBytes within `budgetBytes` (0: no budget), and absent[p] the rounded
// mean of the values dropped at p (the threshold where none were). Unchanged, with maxPerPoint 0,
// when everything fits.
QuantizedPredictions capPredictionsPerPoint(const QuantizedPredictions& predictions, std::size_t budgetBytes, int stepDb);

struct BudgetedPredictions {
    QuantizedPredictions predictions;
    int stepDb = kFineStepDb;
};
// What the build stores: every value at the fine step when that fits `budgetBytes` (0: no
// budget), else at the coarse step when that does, else the coarse step capped per point.
BudgetedPredictions fitPredictionsToBudget(QuantizedPredictions predictions, std::size_t budgetBytes);

// Bytes of the stored values per access point of decoded predictions, as their chunk coded them
// (three a value in layout version 1): what `mapcompiler info` reports. Per-point arrays (row
// starts, absent values) are not in it.
std::vector<std::size_t> predictionBytesPerAccessPoint(const rt::WifiPredictionView& predictions);

}  // namespace libfloor
