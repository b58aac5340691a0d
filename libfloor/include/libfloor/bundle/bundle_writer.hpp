// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Assembles a map bundle from chunk payloads (layout: runtime/include/libfloor_rt/bundle_format.hpp,
// docs/bundle-format.md). The output depends only on the chunks added, in their order.

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

namespace libfloor {

class BundleWriter {
public:
    // Chunks are written in the order they are added.
    void addChunk(std::uint32_t id, std::uint32_t version, std::vector<std::byte> payload);

    // The complete file. `producer` (at most 15 characters are kept) names the writing software.
    std::vector<std::byte> finish(std::string_view producer) const;

private:
    struct Chunk {
        std::uint32_t id;
        std::uint32_t version;
        std::vector<std::byte> payload;
    };
    std::vector<Chunk> m_chunks;
};

}  // namespace libfloor
