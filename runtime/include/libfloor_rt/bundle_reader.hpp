// SPDX-License-Identifier: Apache-2.0
#pragma once

// Opens a bundle's container: checks magic, version, sizes, alignment and every checksum, then
// hands out chunk payloads as byte spans over the caller's memory (no copies). Safe on any input:
// every offset is checked before it is used.

#include <libfloor_rt/bundle_format.hpp>
#include <libfloor_rt/status.hpp>

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace libfloor::rt {

struct ChunkView {
    std::uint32_t id = 0;
    std::uint32_t version = 0;
    std::span<const std::byte> payload;
};

class BundleReader {
public:
    // `bytes` must outlive the reader and start on an 8-byte boundary (a mapped file or the
    // buffer of a BundleFile does). On failure the reader holds no chunks and `detail` says where.
    Status open(std::span<const std::byte> bytes) noexcept;

    const FileHeader& header() const noexcept { return m_header; }
    const std::vector<ChunkView>& chunks() const noexcept { return m_chunks; }

    // The first chunk with this id, or nullptr.
    const ChunkView* find(std::uint32_t id) const noexcept;

    // Human-readable detail of the last failure ("chunk NMSH: checksum 0x1234 != 0x5678").
    const std::string& detail() const noexcept { return m_detail; }

private:
    Status fail(Status status, std::string detail) noexcept;

    FileHeader m_header{};
    std::vector<ChunkView> m_chunks;
    std::string m_detail;
};

// The bytes of a bundle file: memory-mapped where the platform allows (POSIX), otherwise read
// into an aligned buffer. Move-only.
class BundleFile {
public:
    BundleFile() = default;
    ~BundleFile();
    BundleFile(BundleFile&& other) noexcept;
    BundleFile& operator=(BundleFile&& other) noexcept;
    BundleFile(const BundleFile&) = delete;
    BundleFile& operator=(const BundleFile&) = delete;

    Status open(const std::string& path) noexcept;
    std::span<const std::byte> bytes() const noexcept { return {m_data, m_size}; }
    bool isMapped() const noexcept { return m_mapped; }

private:
    void release() noexcept;

    const std::byte* m_data = nullptr;
    std::size_t m_size = 0;
    bool m_mapped = false;
    std::vector<std::uint64_t> m_buffer;  // fallback storage, 8-byte aligned
};

}  // namespace libfloor::rt
