// SPDX-License-Identifier: GPL-3.0-or-later
#include "bundle_chunks.hpp"
#include "sectioned_payload_writer.hpp"

#include <algorithm>
#include <cmath>

namespace libfloor {

std::vector<std::byte> predictionSigmaChunk(const std::vector<double>& sigmaDb, const KrigingHyperparameters& parameters) {
    // 0.25 dB steps: the quantization error (≤ 0.125 dB) is far below any σ a survey gives,
    // and 255 steps reach 63.75 dB.
    constexpr float kStep = 0.25f;
    SectionedPayloadWriter payload;
    ByteWriter header;
    header.put(static_cast<std::uint32_t>(sigmaDb.size()));
    header.put(kStep);
    header.put(static_cast<float>(std::sqrt(parameters.noiseVariance)));
    header.put(static_cast<float>(std::sqrt(parameters.noiseVariance + parameters.signalVariance)));
    header.put(static_cast<float>(parameters.lengthScale));
    for (int i = 0; i < 3; ++i) header.put(std::uint32_t{0});
    payload.addSection(1, sizeof(rt::WifiSigmaHeaderRecord), header);
    ByteWriter codes;
    for (double sigma : sigmaDb) {
        const double steps = std::isfinite(sigma) ? std::round(sigma / kStep) : 255.0;
        codes.put(static_cast<std::uint8_t>(std::clamp(steps, 1.0, 255.0)));
    }
    payload.addSection(static_cast<std::uint32_t>(sigmaDb.size()), sizeof(std::uint8_t), codes);
    return payload.finish();
}

}  // namespace libfloor
