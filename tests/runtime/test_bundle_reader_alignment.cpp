// SPDX-License-Identifier: Apache-2.0
// The bundle reader's alignment rules are the format's (8 bytes), not the platform's alignof:
// on 32-bit x86 a uint64_t aligns to 4 bytes, and a reader going by alignof would accept there
// what it refuses on a 64-bit machine. Bundles written here by hand, so the test runs in a
// runtime-only (-m32) build.

#include <libfloor_rt/bundle_reader.hpp>
#include <libfloor_rt/crc32.hpp>

#include <gtest/gtest.h>

#include <cstddef>
#include <cstring>
#include <vector>

namespace libfloor::rt {
namespace {

// One chunk "DATA" of five bytes; the chunk table at `tableOffset` (64 in every bundle
// mapcompiler writes), the payload on the next 64-byte boundary after it.
std::vector<std::byte> oneChunkBundle(std::uint64_t tableOffset) {
    const std::uint64_t payloadOffset = (tableOffset + sizeof(ChunkEntry) + kChunkAlignment - 1) / kChunkAlignment * kChunkAlignment;
    const std::byte payload[5] = {std::byte{'h'}, std::byte{'e'}, std::byte{'l'}, std::byte{'l'}, std::byte{'o'}};
    std::vector<std::byte> file(payloadOffset + sizeof payload);
    std::memcpy(file.data() + payloadOffset, payload, sizeof payload);

    ChunkEntry entry{};
    entry.id = fourcc("DATA");
    entry.version = 1;
    entry.offset = payloadOffset;
    entry.size = sizeof payload;
    entry.crc = crc32(payload);
    std::memcpy(file.data() + tableOffset, &entry, sizeof entry);

    FileHeader header{};
    std::memcpy(header.magic, kBundleMagic, sizeof kBundleMagic);
    header.versionMajor = kBundleVersionMajor;
    header.versionMinor = kBundleVersionMinor;
    header.headerSize = sizeof(FileHeader);
    header.fileSize = file.size();
    header.chunkTableOffset = tableOffset;
    header.chunkCount = 1;
    header.chunkTableCrc = crc32(std::span(file).subspan(tableOffset, sizeof entry));
    std::memcpy(file.data(), &header, sizeof header);
    header.headerCrc = crc32(std::span(file).first(offsetof(FileHeader, headerCrc)));
    std::memcpy(file.data(), &header, sizeof header);
    return file;
}

// The bytes copied to `shift` bytes past an 8-byte boundary.
struct Placed {
    Placed(const std::vector<std::byte>& bytes, std::size_t shift) : storage(bytes.size() / 8 + 2), size(bytes.size()) {
        base = reinterpret_cast<std::byte*>(storage.data()) + shift;
        std::memcpy(base, bytes.data(), bytes.size());
    }
    std::span<const std::byte> span() const { return {base, size}; }
    std::vector<std::uint64_t> storage;
    std::byte* base = nullptr;
    std::size_t size;
};

TEST(BundleReaderAlignment, HandWrittenBundleOpens) {
    BundleReader reader;
    ASSERT_EQ(reader.open(Placed(oneChunkBundle(64), 0).span()), Status::Ok) << reader.detail();
    ASSERT_EQ(reader.chunks().size(), 1u);
    EXPECT_EQ(reader.chunks()[0].payload.size(), 5u);
}

TEST(BundleReaderAlignment, BytesOnAFourByteBoundaryAreRefused) {
    BundleReader reader;
    EXPECT_EQ(reader.open(Placed(oneChunkBundle(64), 4).span()), Status::Misaligned);
    EXPECT_EQ(reader.detail(), "bundle bytes do not start on an 8-byte boundary");
}

TEST(BundleReaderAlignment, ChunkTableOnAFourByteBoundaryIsRefused) {
    BundleReader reader;
    EXPECT_EQ(reader.open(Placed(oneChunkBundle(68), 0).span()), Status::Misaligned);
    EXPECT_EQ(reader.detail(), "chunk table is not 8-byte aligned");
    // An 8-byte aligned table after a gap is the format's: accepted.
    EXPECT_EQ(reader.open(Placed(oneChunkBundle(72), 0).span()), Status::Ok) << reader.detail();
}

}  // namespace
}  // namespace libfloor::rt
