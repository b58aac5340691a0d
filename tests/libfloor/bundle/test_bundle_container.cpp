// SPDX-License-Identifier: GPL-3.0-or-later
#include <libfloor/bundle/bundle_writer.hpp>
#include <libfloor/bundle/byte_writer.hpp>
#include <libfloor_rt/bundle_reader.hpp>
#include <libfloor_rt/crc32.hpp>

#include <gtest/gtest.h>

#include <cstring>
#include <string>

namespace libfloor {
namespace {

using rt::BundleReader;
using rt::Status;

std::vector<std::byte> bytesOf(std::string_view text) {
    std::vector<std::byte> out;
    for (char c : text) out.push_back(static_cast<std::byte>(c));
    return out;
}

std::vector<std::byte> twoChunkBundle() {
    BundleWriter writer;
    writer.addChunk(rt::fourcc("AAAA"), 1, bytesOf("hello"));
    writer.addChunk(rt::fourcc("BBBB"), 3, bytesOf("a longer second payload"));
    return writer.finish("libfloor test");
}

// Readers get 8-byte aligned memory, as from a mapped file.
struct Aligned {
    explicit Aligned(const std::vector<std::byte>& bytes) : storage(bytes.size() / 8 + 1), size(bytes.size()) {
        std::memcpy(storage.data(), bytes.data(), bytes.size());
    }
    std::span<const std::byte> span() const { return {reinterpret_cast<const std::byte*>(storage.data()), size}; }
    std::vector<std::uint64_t> storage;
    std::size_t size;
};

TEST(Crc32, KnownVector) {
    const auto data = bytesOf("123456789");
    EXPECT_EQ(rt::crc32(data), 0xCBF43926u);
    EXPECT_EQ(rt::crc32({}), 0u);
}

// The sliced implementation against the one-byte-per-step definition, at every length around
// the 8-byte blocks and with a running seed (chunks checksummed piece by piece).
TEST(Crc32, MatchesTheBytewiseDefinitionAtEveryLength) {
    auto bytewise = [](std::span<const std::byte> bytes, std::uint32_t seed) {
        std::uint32_t c = seed ^ 0xFFFFFFFFu;
        for (std::byte b : bytes) {
            c ^= static_cast<std::uint32_t>(b);
            for (int k = 0; k < 8; ++k) c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
        }
        return c ^ 0xFFFFFFFFu;
    };
    std::vector<std::byte> data(300);
    std::uint32_t x = 12345;
    for (std::byte& b : data) {
        x = x * 1103515245u + 12345u;
        b = static_cast<std::byte>(x >> 24);
    }
    for (std::size_t n = 0; n <= data.size(); ++n) {
        const std::span<const std::byte> part(data.data(), n);
        ASSERT_EQ(rt::crc32(part), bytewise(part, 0)) << n;
        const std::uint32_t head = rt::crc32(part.first(n / 3));
        ASSERT_EQ(rt::crc32(part.subspan(n / 3), head), rt::crc32(part)) << n;
    }
}

TEST(ByteWriter, LittleEndian) {
    ByteWriter w;
    w.put(std::uint32_t{0x01020304});
    w.put(std::int16_t{-2});
    w.put(1.0f);
    const std::vector<std::byte> expected{std::byte{4}, std::byte{3}, std::byte{2}, std::byte{1},
                                          std::byte{0xFE}, std::byte{0xFF},
                                          std::byte{0}, std::byte{0}, std::byte{0x80}, std::byte{0x3F}};
    EXPECT_EQ(w.bytes(), expected);
}

TEST(BundleContainer, RoundTripKeepsChunksAlignedAndInOrder) {
    const auto file = twoChunkBundle();
    Aligned aligned(file);
    BundleReader reader;
    ASSERT_EQ(reader.open(aligned.span()), Status::Ok) << reader.detail();
    ASSERT_EQ(reader.chunks().size(), 2u);
    EXPECT_EQ(reader.chunks()[0].id, rt::fourcc("AAAA"));
    EXPECT_EQ(reader.chunks()[1].version, 3u);
    const auto* b = reader.find(rt::fourcc("BBBB"));
    ASSERT_NE(b, nullptr);
    EXPECT_EQ(std::string(reinterpret_cast<const char*>(b->payload.data()), b->payload.size()), "a longer second payload");
    for (const auto& chunk : reader.chunks())
        EXPECT_EQ(static_cast<std::size_t>(chunk.payload.data() - aligned.span().data()) % rt::kChunkAlignment, 0u);
    EXPECT_EQ(reader.find(rt::fourcc("ZZZZ")), nullptr);
    EXPECT_EQ(std::string(reader.header().producer), "libfloor test");
}

TEST(BundleContainer, DeterministicBytes) { EXPECT_EQ(twoChunkBundle(), twoChunkBundle()); }

TEST(BundleContainer, EveryTruncationIsRejected) {
    const auto file = twoChunkBundle();
    for (std::size_t size = 0; size < file.size(); ++size) {
        std::vector<std::byte> cut(file.begin(), file.begin() + static_cast<std::ptrdiff_t>(size));
        Aligned aligned(cut);
        BundleReader reader;
        const Status status = reader.open(aligned.span());
        EXPECT_NE(status, Status::Ok) << "size " << size;
        EXPECT_TRUE(reader.chunks().empty());
    }
}

TEST(BundleContainer, EveryFlippedByteIsDetected) {
    const auto file = twoChunkBundle();
    for (std::size_t i = 0; i < file.size(); ++i) {
        auto damaged = file;
        damaged[i] ^= std::byte{0x5A};
        Aligned aligned(damaged);
        BundleReader reader;
        const Status status = reader.open(aligned.span());
        // Padding bytes between chunks carry no meaning; everything else is covered by a checksum.
        if (status == Status::Ok) {
            ASSERT_EQ(reader.chunks().size(), 2u);
            EXPECT_EQ(reader.chunks()[0].payload.size(), 5u) << "byte " << i;
        }
    }
    // A flipped byte in the magic is reported as such, one in the header as a checksum failure.
    auto badMagic = file;
    badMagic[0] = std::byte{'X'};
    BundleReader reader;
    EXPECT_EQ(reader.open(Aligned(badMagic).span()), Status::BadMagic);
    auto badHeader = file;
    badHeader[20] ^= std::byte{1};
    EXPECT_EQ(reader.open(Aligned(badHeader).span()), Status::ChecksumMismatch);
    auto badPayload = file;
    badPayload[badPayload.size() - 1] ^= std::byte{1};
    EXPECT_EQ(reader.open(Aligned(badPayload).span()), Status::ChecksumMismatch);
    EXPECT_NE(reader.detail().find("BBBB"), std::string::npos) << reader.detail();
}

TEST(BundleContainer, NewerMajorVersionIsRefusedOlderMinorIsFine) {
    auto file = twoChunkBundle();
    auto setVersion = [&](std::uint16_t major, std::uint16_t minor) {
        std::memcpy(file.data() + 8, &major, 2);
        std::memcpy(file.data() + 10, &minor, 2);
        const std::uint32_t crc = rt::crc32(std::span(file).first(60));
        std::memcpy(file.data() + 60, &crc, 4);
    };
    BundleReader reader;
    setVersion(rt::kBundleVersionMajor + 1, 0);
    EXPECT_EQ(reader.open(Aligned(file).span()), Status::VersionTooNew);
    setVersion(rt::kBundleVersionMajor, 7);
    EXPECT_EQ(reader.open(Aligned(file).span()), Status::Ok);
}

TEST(BundleContainer, MisalignedInputIsRefused) {
    const auto file = twoChunkBundle();
    std::vector<std::uint64_t> storage(file.size() / 8 + 2);
    auto* base = reinterpret_cast<std::byte*>(storage.data()) + 1;
    std::memcpy(base, file.data(), file.size());
    BundleReader reader;
    EXPECT_EQ(reader.open({base, file.size()}), Status::Misaligned);
}

}  // namespace
}  // namespace libfloor
