// SPDX-License-Identifier: Apache-2.0
#pragma once

// The byte coding of one point's Wi-Fi predictions in WPMV/WPGV layout version 2
// (docs/bundle-format.md): the point's stored values in ascending access-point order, each as
//
//   one byte     high nibble: access-point delta − 1 (0…14), 15 = a varint follows
//                low nibble:  level 0…14 (value = base + level × step), 15 = an int8 follows
//   [varint]     when the high nibble is 15: delta − 16, LEB128, at most 3 bytes
//   [int8]       when the low nibble is 15: the value in dBm (≥ threshold)
//
// The delta of the first value is its access-point index + 1. The base is the point's absent
// value (the threshold, or where the budget capped the point the mean of the values it left out,
// never above the weakest value kept), so the levels start where the point's values start.
// Shared by the writer (libfloor) and the reader here, so both agree on every byte count.

#include <cstddef>
#include <cstdint>

namespace libfloor::rt {

inline constexpr unsigned kPredictionEscape = 15;          // nibble value: the long form follows
inline constexpr unsigned kPredictionShortDeltas = 15;     // deltas 1…15 fit the high nibble
inline constexpr unsigned kPredictionShortLevels = 15;     // levels 0…14 fit the low nibble
inline constexpr std::size_t kPredictionMaxVarintBytes = 3; // 21 bits: any uint16 delta

// The level of an int8 value ≥ base at `step` dB: rounded to the nearest step (halves up), so
// it reads back within step / 2; kPredictionEscape when it is beyond the short levels (or below
// the base, which the writer never produces).
constexpr unsigned predictionLevel(int value, int base, int step) noexcept {
    if (value < base) return kPredictionEscape;
    const int level = (value - base + step / 2) / step;
    return level < static_cast<int>(kPredictionShortLevels) ? static_cast<unsigned>(level) : kPredictionEscape;
}

constexpr std::size_t varintBytes(std::uint32_t value) noexcept {
    std::size_t n = 1;
    while (value >= 0x80u) {
        value >>= 7;
        ++n;
    }
    return n;
}

// Bytes one value takes: `delta` ≥ 1 from the previous stored access point (or index + 1).
constexpr std::size_t predictionValueBytes(std::uint32_t delta, unsigned level) noexcept {
    std::size_t n = 1;
    if (delta > kPredictionShortDeltas) n += varintBytes(delta - (kPredictionShortDeltas + 1));
    if (level == kPredictionEscape) n += 1;
    return n;
}

// Appends one value to `out` (a vector of bytes or anything with push_back(std::uint8_t)).
template <typename Bytes>
void appendPredictionValue(Bytes& out, std::uint32_t delta, unsigned level, std::int8_t value) {
    const bool longDelta = delta > kPredictionShortDeltas;
    const unsigned high = longDelta ? kPredictionEscape : delta - 1;
    out.push_back(static_cast<std::uint8_t>(high << 4 | level));
    if (longDelta) {
        std::uint32_t rest = delta - (kPredictionShortDeltas + 1);
        while (rest >= 0x80u) {
            out.push_back(static_cast<std::uint8_t>(0x80u | (rest & 0x7Fu)));
            rest >>= 7;
        }
        out.push_back(static_cast<std::uint8_t>(rest));
    }
    if (level == kPredictionEscape) out.push_back(static_cast<std::uint8_t>(value));
}

}  // namespace libfloor::rt
