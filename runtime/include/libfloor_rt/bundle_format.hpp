// SPDX-License-Identifier: Apache-2.0
#pragma once

// The container layout of a map bundle (*.floorbundle), shared by the writer in libfloor and
// the reader here. docs/bundle-format.md describes it for other implementations.
//
//   offset 0   FileHeader (64 bytes)
//   offset 64  ChunkEntry[chunkCount] (32 bytes each)
//   then       chunk payloads, each starting at a multiple of kChunkAlignment, zero padded
//
// All integers and floats are little-endian. Payloads are arrays of the fixed-size records
// declared next to each chunk's reader, so a little-endian reader uses them in place from a
// memory-mapped file. A reader skips chunks whose id it does not know; a newer minor version
// only adds chunks or appends fields that older readers ignore, a newer major version is refused.

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace libfloor::rt {

inline constexpr char kBundleMagic[8] = {'F', 'L', 'O', 'O', 'R', 'B', 'N', 'D'};
// 1.1: the optional WSMV/WSGV chunks. 2.0: WPMV/WPGV in compact rows (layout version 2); this
// reader still reads 1.x bundles.
inline constexpr std::uint16_t kBundleVersionMajor = 2;
inline constexpr std::uint16_t kBundleVersionMinor = 0;
inline constexpr std::size_t kChunkAlignment = 64;  // cache line; more than any record needs
// Where a bundle's bytes and its chunk table must start. A figure of the format, not alignof:
// 64-bit integers and doubles align to 4 on 32-bit x86, and every platform must accept the same files.
inline constexpr std::size_t kBundleAlignment = 8;

// A chunk id is four ASCII characters read as a little-endian 32-bit integer ("NMSH").
constexpr std::uint32_t fourcc(const char (&id)[5]) noexcept {
    return static_cast<std::uint32_t>(static_cast<unsigned char>(id[0])) |
           static_cast<std::uint32_t>(static_cast<unsigned char>(id[1])) << 8 |
           static_cast<std::uint32_t>(static_cast<unsigned char>(id[2])) << 16 |
           static_cast<std::uint32_t>(static_cast<unsigned char>(id[3])) << 24;
}

struct FileHeader {
    char magic[8];                  // kBundleMagic
    std::uint16_t versionMajor;
    std::uint16_t versionMinor;
    std::uint32_t headerSize;       // sizeof(FileHeader); lets a later minor version grow it
    std::uint64_t fileSize;         // the whole file, to detect truncation
    std::uint64_t chunkTableOffset;
    std::uint32_t chunkCount;
    std::uint32_t chunkTableCrc;    // CRC-32 of the chunk table's bytes
    char producer[16];              // e.g. "libfloor 0.1.0", zero padded; informative only
    std::uint32_t reserved;         // zero
    std::uint32_t headerCrc;        // CRC-32 of the 60 bytes before it
};
static_assert(sizeof(FileHeader) == 64);

struct ChunkEntry {
    std::uint32_t id;       // fourcc
    std::uint32_t version;  // the chunk's own layout version
    std::uint64_t offset;   // from the start of the file, a multiple of kChunkAlignment
    std::uint64_t size;     // payload bytes, without padding
    std::uint32_t crc;      // CRC-32 of the payload
    std::uint32_t flags;    // reserved, zero
};
static_assert(sizeof(ChunkEntry) == 32);

// Four characters of an id, for messages ("NMSH").
struct FourccText {
    char text[5];
    std::string_view view() const noexcept { return {text, 4}; }
};
constexpr FourccText fourccText(std::uint32_t id) noexcept {
    FourccText t{};
    for (int i = 0; i < 4; ++i) {
        const char c = static_cast<char>((id >> (8 * i)) & 0xFFu);
        t.text[i] = (c >= 32 && c < 127) ? c : '?';
    }
    t.text[4] = '\0';
    return t;
}

}  // namespace libfloor::rt
