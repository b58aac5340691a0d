// SPDX-License-Identifier: GPL-3.0-or-later
// MapBundle::open on damaged bundles: every Status it can return, truncation at every 64-byte
// boundary, random byte flips in the container and inside chunks whose checksums were fixed up
// (what a buggy writer would produce). Nothing may crash or read out of bounds (the fuzz target
// runs the same under AddressSanitizer); every damage the checksums cover must be reported.
#include "bundle_test_support.hpp"

#include <libfloor/bundle/bundle_writer.hpp>
#include <libfloor_rt/bundle_format.hpp>
#include <libfloor_rt/bundle_records.hpp>
#include <libfloor_rt/crc32.hpp>
#include <libfloor_rt/map_bundle.hpp>

#include <gtest/gtest.h>

#include <random>

namespace libfloor {
namespace {

using rt::MapBundle;
using rt::Status;
using testing::AlignedBytes;

std::string errorsOf(const MapBuildResult& result) {
    std::string text;
    for (const Diagnostic& d : result.diagnostics)
        if (d.severity == Severity::Error) text += d.message + "\n";
    return text;
}

// The office without the grid: ~170 KB, so that thousands of opens stay quick.
const std::vector<std::byte>& smallBundle() {
    static const std::vector<std::byte> bytes = [] {
        MapBuildOptions options;
        options.includeGrid = false;
        const MapBuildResult result = buildMapBundle(testing::officeBuilding(), options);
        if (!result.ok) throw std::runtime_error(errorsOf(result));
        return result.bundle;
    }();
    return bytes;
}

Status openBytes(const std::vector<std::byte>& bytes, std::string* detail = nullptr) {
    AlignedBytes aligned(bytes);
    MapBundle bundle;
    const Status status = bundle.open(aligned.span());
    if (detail) *detail = bundle.detail();
    return status;
}

struct Chunk {
    std::uint32_t id;
    std::uint32_t version;
    std::vector<std::byte> payload;
};

std::vector<Chunk> chunksOf(const std::vector<std::byte>& bytes) {
    AlignedBytes aligned(bytes);
    rt::BundleReader reader;
    if (reader.open(aligned.span()) != Status::Ok) throw std::runtime_error(reader.detail());
    std::vector<Chunk> chunks;
    for (const rt::ChunkView& c : reader.chunks()) chunks.push_back({c.id, c.version, {c.payload.begin(), c.payload.end()}});
    return chunks;
}

std::vector<std::byte> assemble(const std::vector<Chunk>& chunks) {
    BundleWriter writer;
    for (const Chunk& c : chunks) writer.addChunk(c.id, c.version, c.payload);
    return writer.finish("damage test");
}

Chunk& chunk(std::vector<Chunk>& chunks, const char (&id)[5]) {
    for (Chunk& c : chunks)
        if (c.id == rt::fourcc(id)) return c;
    throw std::runtime_error(std::string("no chunk ") + id);
}

rt::SectionEntry section(const Chunk& c, std::uint32_t index) {
    rt::SectionEntry entry;
    std::memcpy(&entry, c.payload.data() + 8 + index * sizeof(rt::SectionEntry), sizeof entry);
    return entry;
}

template <typename T>
void poke(Chunk& c, std::size_t offset, T value) {
    std::memcpy(c.payload.data() + offset, &value, sizeof value);
}

// The status after `edit` changed a copy of the small bundle's chunks and the container was rebuilt.
template <typename Edit>
Status afterEdit(Edit edit, std::string* detail = nullptr) {
    std::vector<Chunk> chunks = chunksOf(smallBundle());
    edit(chunks);
    return openBytes(assemble(chunks), detail);
}

void fixHeaderCrc(std::vector<std::byte>& bytes) {
    const std::uint32_t crc = rt::crc32(std::span(bytes).first(offsetof(rt::FileHeader, headerCrc)));
    std::memcpy(bytes.data() + offsetof(rt::FileHeader, headerCrc), &crc, 4);
}

TEST(MapBundleDamage, TheUndamagedBundleOpens) {
    std::string detail;
    EXPECT_EQ(openBytes(smallBundle(), &detail), Status::Ok) << detail;
    EXPECT_EQ(afterEdit([](std::vector<Chunk>&) {}), Status::Ok);
    // The office has references: its bundle carries the survey correction's sigma.
    AlignedBytes aligned(smallBundle());
    MapBundle bundle;
    ASSERT_EQ(bundle.open(aligned.span()), Status::Ok);
    EXPECT_EQ(bundle.meshPredictions().sigma.size(), bundle.meshPredictions().pointCount);
    // A bundle without it (older, or built without survey data) opens with an empty view.
    EXPECT_EQ(afterEdit([](auto& chunks) { std::erase_if(chunks, [](const Chunk& c) { return c.id == rt::kChunkWifiSigmaMesh; }); }),
              Status::Ok);
}

TEST(MapBundleDamage, BadSigmaChunksNameWhatIsWrong) {
    std::string detail;
    // Sigma without the predictions it belongs to.
    EXPECT_EQ(afterEdit([](auto& chunks) { std::erase_if(chunks, [](const Chunk& c) { return c.id == rt::kChunkWifiMesh; }); }, &detail),
              Status::MissingChunk);
    EXPECT_NE(detail.find("WSMV: prediction sigma without a WPMV chunk"), std::string::npos) << detail;
    EXPECT_EQ(afterEdit([](auto& chunks) {
                  Chunk copy = chunk(chunks, "WSMV");
                  copy.id = rt::kChunkWifiSigmaGrid;
                  chunks.push_back(copy);
              }, &detail),
              Status::MissingChunk);
    EXPECT_NE(detail.find("WSGV"), std::string::npos) << detail;
    // The header's point count.
    EXPECT_EQ(afterEdit([](auto& chunks) {
                  Chunk& c = chunk(chunks, "WSMV");
                  poke(c, section(c, 0).offset, std::uint32_t{7});
              }, &detail),
              Status::InconsistentIndices);
    EXPECT_NE(detail.find("sigma for 7 points, the predictions have"), std::string::npos) << detail;
    // Fewer codes than points.
    EXPECT_EQ(afterEdit([](auto& chunks) {
                  Chunk& c = chunk(chunks, "WSMV");
                  poke(c, 8 + 1 * sizeof(rt::SectionEntry) + 4, section(c, 1).count - 1);
              }, &detail),
              Status::InconsistentIndices);
    EXPECT_NE(detail.find("sigma codes for"), std::string::npos) << detail;
    // Codes of the wrong record size (half as many records, so that they still fit).
    EXPECT_EQ(afterEdit([](auto& chunks) {
                  Chunk& c = chunk(chunks, "WSMV");
                  poke(c, 8 + 1 * sizeof(rt::SectionEntry) + 4, section(c, 1).count / 2);
                  poke(c, 8 + 1 * sizeof(rt::SectionEntry) + 8, std::uint32_t{2});
              }, &detail),
              Status::InconsistentIndices);
    EXPECT_NE(detail.find("sigma codes: records of 2 bytes, expected 1"), std::string::npos) << detail;
    // A zero, negative or non-finite step; a code 0.
    for (const float step : {0.0f, -0.25f, std::numeric_limits<float>::quiet_NaN()}) {
        EXPECT_EQ(afterEdit([step](auto& chunks) {
                      Chunk& c = chunk(chunks, "WSMV");
                      poke(c, section(c, 0).offset + 4, step);
                  }, &detail),
                  Status::InconsistentIndices);
        EXPECT_NE(detail.find("sigma step"), std::string::npos) << detail;
    }
    EXPECT_EQ(afterEdit([](auto& chunks) {
                  Chunk& c = chunk(chunks, "WSMV");
                  poke(c, section(c, 1).offset + 3, std::uint8_t{0});
              }, &detail),
              Status::InconsistentIndices);
    EXPECT_NE(detail.find("point 3: sigma code 0"), std::string::npos) << detail;
    // Two header records; a newer layout version.
    EXPECT_EQ(afterEdit([](auto& chunks) {
                  Chunk& c = chunk(chunks, "WSMV");
                  poke(c, 8 + 4, std::uint32_t{2});
              }),
              Status::InconsistentIndices);
    EXPECT_EQ(afterEdit([](auto& chunks) { chunk(chunks, "WSMV").version = rt::kChunkLayoutVersion + 1; }, &detail),
              Status::VersionTooNew);
    EXPECT_NE(detail.find("WSMV"), std::string::npos) << detail;
}

TEST(MapBundleDamage, ContainerStatuses) {
    std::vector<std::byte> bytes = smallBundle();
    bytes[0] = std::byte{'X'};
    EXPECT_EQ(openBytes(bytes), Status::BadMagic);

    bytes = smallBundle();
    const std::uint16_t major = rt::kBundleVersionMajor + 1;
    std::memcpy(bytes.data() + offsetof(rt::FileHeader, versionMajor), &major, 2);
    fixHeaderCrc(bytes);
    EXPECT_EQ(openBytes(bytes), Status::VersionTooNew);

    bytes = smallBundle();
    bytes[bytes.size() - 1] ^= std::byte{0x01};  // the last payload byte
    EXPECT_EQ(openBytes(bytes), Status::ChecksumMismatch);

    bytes = smallBundle();
    bytes.resize(bytes.size() - 1);
    EXPECT_EQ(openBytes(bytes), Status::Truncated);

    bytes = smallBundle();
    AlignedBytes shifted(std::vector<std::byte>(bytes.size() + 1));
    std::memcpy(shifted.data() + 1, bytes.data(), bytes.size());
    MapBundle bundle;
    EXPECT_EQ(bundle.open(shifted.span().subspan(1)), Status::Misaligned);
    EXPECT_TRUE(bundle.navMesh().triangles.empty());  // a failed open leaves nothing behind
}

TEST(MapBundleDamage, ChunkLevelStatuses) {
    std::string detail;
    EXPECT_EQ(afterEdit([](auto& chunks) { std::erase_if(chunks, [](const Chunk& c) { return c.id == rt::kChunkNavMesh; }); }, &detail),
              Status::MissingChunk);
    EXPECT_NE(detail.find("NMSH"), std::string::npos) << detail;
    EXPECT_EQ(afterEdit([](auto& chunks) { std::erase_if(chunks, [](const Chunk& c) { return c.id == rt::kChunkMetadata; }); }),
              Status::MissingChunk);
    EXPECT_EQ(afterEdit([](auto& chunks) { chunk(chunks, "NMSH").version = rt::kChunkLayoutVersion + 1; }, &detail),
              Status::VersionTooNew);
    EXPECT_NE(detail.find("NMSH"), std::string::npos) << detail;
    EXPECT_EQ(afterEdit([](auto& chunks) { chunks.push_back(chunk(chunks, "PLCS")); }), Status::InconsistentIndices);
    // Grid predictions without a grid.
    EXPECT_EQ(afterEdit([](auto& chunks) {
                  Chunk copy = chunk(chunks, "WPMV");
                  copy.id = rt::kChunkWifiGrid;
                  chunks.push_back(copy);
              }),
              Status::MissingChunk);
    // Unknown chunks are skipped.
    EXPECT_EQ(afterEdit([](auto& chunks) { chunks.push_back({rt::fourcc("ZZZZ"), 7, {std::byte{1}, std::byte{2}}}); }), Status::Ok);
}

TEST(MapBundleDamage, InconsistentIndicesNameTheRecord) {
    std::string detail;
    // Triangle 0's first vertex index past the vertex array.
    EXPECT_EQ(afterEdit([](auto& chunks) {
                  Chunk& mesh = chunk(chunks, "NMSH");
                  poke(mesh, section(mesh, 2).offset, section(mesh, 1).count);
              }, &detail),
              Status::InconsistentIndices);
    EXPECT_NE(detail.find("triangle 0: vertex index"), std::string::npos) << detail;
    // Triangle 3's second neighbour past the triangle array.
    EXPECT_EQ(afterEdit([](auto& chunks) {
                  Chunk& mesh = chunk(chunks, "NMSH");
                  poke(mesh, section(mesh, 2).offset + 3 * sizeof(rt::NavTriangle) + 16, std::int32_t(section(mesh, 2).count));
              }, &detail),
              Status::InconsistentIndices);
    EXPECT_NE(detail.find("triangle 3: neighbour"), std::string::npos) << detail;
    // A triangle's element index.
    EXPECT_EQ(afterEdit([](auto& chunks) {
                  Chunk& mesh = chunk(chunks, "NMSH");
                  poke(mesh, section(mesh, 2).offset + 28, std::uint32_t{0xFFFFFF});
              }),
              Status::InconsistentIndices);
    // A prediction's access point index >= the access point count: point 0's first value
    // (compact rows, layout version 2) made a varint delta of 65551.
    EXPECT_EQ(afterEdit([](auto& chunks) {
                  Chunk& wp = chunk(chunks, "WPMV");
                  poke(wp, section(wp, 3).offset, std::uint32_t{0x03FFFFF0u});
              }, &detail),
              Status::InconsistentIndices);
    EXPECT_NE(detail.find("point 0: access point index 65550"), std::string::npos) << detail;
    // rowStart not monotone.
    EXPECT_EQ(afterEdit([](auto& chunks) {
                  Chunk& wp = chunk(chunks, "WPMV");
                  const rt::SectionEntry starts = section(wp, 1);
                  poke(wp, starts.offset + 4 * (starts.count / 2), std::uint32_t{0});
              }, &detail),
              Status::InconsistentIndices);
    EXPECT_NE(detail.find("rowStart not monotone"), std::string::npos) << detail;
    // A string reference past the string table.
    EXPECT_EQ(afterEdit([](auto& chunks) {
                  Chunk& meta = chunk(chunks, "META");
                  poke(meta, section(meta, 1).offset + 4, std::uint32_t{1u << 30});  // floor 0 id length
              }, &detail),
              Status::InconsistentIndices);
    EXPECT_NE(detail.find("floor 0 id"), std::string::npos) << detail;
    // A floor index past the floors.
    EXPECT_EQ(afterEdit([](auto& chunks) {
                  Chunk& places = chunk(chunks, "PLCS");
                  poke(places, section(places, 0).offset + 24, std::uint16_t{77});
              }, &detail),
              Status::InconsistentIndices);
    EXPECT_NE(detail.find("place 0: floor index 77"), std::string::npos) << detail;
    // A section that claims more records than the payload holds.
    EXPECT_EQ(afterEdit([](auto& chunks) {
                  Chunk& display = chunk(chunks, "DISP");
                  poke(display, 8 + 2 * sizeof(rt::SectionEntry) + 4, std::uint32_t{0x7FFFFFFF});
              }),
              Status::Truncated);
    // An in-place array with the wrong record size.
    EXPECT_EQ(afterEdit([](auto& chunks) {
                  Chunk& mesh = chunk(chunks, "NMSH");
                  poke(mesh, 8 + 1 * sizeof(rt::SectionEntry) + 8, std::uint32_t{8});
              }),
              Status::InconsistentIndices);
    // A polygon whose points do not continue where the previous run ended.
    EXPECT_EQ(afterEdit([](auto& chunks) {
                  Chunk& display = chunk(chunks, "DISP");
                  poke(display, section(display, 0).offset + sizeof(rt::DisplayPolygonRecord) + 4, std::uint32_t{0});
              }),
              Status::InconsistentIndices);
    // A non-finite vertex.
    EXPECT_EQ(afterEdit([](auto& chunks) {
                  Chunk& mesh = chunk(chunks, "NMSH");
                  poke(mesh, section(mesh, 1).offset, std::numeric_limits<float>::quiet_NaN());
              }),
              Status::InconsistentIndices);
}

TEST(MapBundleDamage, TruncationAtEvery64ByteBoundaryIsReported) {
    const std::vector<std::byte>& full = testing::officeBundle().bundle;
    ASSERT_FALSE(full.empty());
    const AlignedBytes aligned(full);
    std::size_t cuts = 0;
    for (std::size_t size = 0; size < full.size(); size += 64) {
        MapBundle bundle;
        ASSERT_NE(bundle.open(aligned.span().first(size)), Status::Ok) << "cut at " << size;
        ++cuts;
    }
    EXPECT_GT(cuts, 1000u);
    // The same with the header's file size patched to the cut, so that the reader gets past the
    // size check and meets the chunks themselves.
    const std::vector<std::byte>& small = smallBundle();
    for (std::size_t size = 64; size < small.size(); size += 64) {
        std::vector<std::byte> cut(small.begin(), small.begin() + static_cast<std::ptrdiff_t>(size));
        const std::uint64_t fileSize = size;
        std::memcpy(cut.data() + offsetof(rt::FileHeader, fileSize), &fileSize, 8);
        fixHeaderCrc(cut);
        ASSERT_NE(openBytes(cut), Status::Ok) << "cut at " << size;
    }
}

// Bytes covered by a checksum: header, chunk table and payloads (not the zero padding).
std::vector<bool> coveredBytes(const std::vector<std::byte>& bytes) {
    std::vector<bool> covered(bytes.size(), false);
    AlignedBytes aligned(bytes);
    rt::BundleReader reader;
    EXPECT_EQ(reader.open(aligned.span()), Status::Ok);
    const std::size_t tableEnd = sizeof(rt::FileHeader) + reader.chunks().size() * sizeof(rt::ChunkEntry);
    for (std::size_t i = 0; i < tableEnd; ++i) covered[i] = true;
    for (const rt::ChunkView& c : reader.chunks()) {
        const auto offset = static_cast<std::size_t>(c.payload.data() - aligned.span().data());
        for (std::size_t i = 0; i < c.payload.size(); ++i) covered[offset + i] = true;
    }
    return covered;
}

TEST(MapBundleDamage, RandomByteFlipsAreAlwaysReported) {
    const std::vector<std::byte>& original = smallBundle();
    const std::vector<bool> covered = coveredBytes(original);
    std::mt19937_64 rng(20261216);
    int flips = 0;
    while (flips < 1500) {
        const std::size_t at = rng() % original.size();
        if (!covered[at]) continue;
        std::vector<std::byte> bytes = original;
        bytes[at] ^= static_cast<std::byte>(1u + rng() % 255u);
        ASSERT_NE(openBytes(bytes), Status::Ok) << "flip at " << at;
        ++flips;
    }
}

// A chunk whose checksum matches damaged content (a writer bug, or deliberate): the decoders
// must either refuse it or hand out only in-range indices.
TEST(MapBundleDamage, RandomFlipsInsideChunksNeverBreakTheInvariants) {
    const std::vector<Chunk> original = chunksOf(smallBundle());
    std::mt19937_64 rng(7);
    int refused = 0;
    int accepted = 0;
    for (int trial = 0; trial < 3000; ++trial) {
        std::vector<Chunk> chunks = original;
        Chunk& target = chunks[rng() % chunks.size()];
        if (target.payload.empty()) continue;
        const int count = 1 + static_cast<int>(rng() % 4);
        for (int k = 0; k < count; ++k) target.payload[rng() % target.payload.size()] ^= static_cast<std::byte>(1u + rng() % 255u);
        const std::vector<std::byte> bytes = assemble(chunks);
        AlignedBytes aligned(bytes);
        MapBundle bundle;
        if (bundle.open(aligned.span()) != Status::Ok) {
            EXPECT_FALSE(bundle.detail().empty());
            ++refused;
            continue;
        }
        ++accepted;
        const rt::NavMeshView& mesh = bundle.navMesh();
        for (const rt::NavTriangle& t : mesh.triangles) {
            for (int i = 0; i < 3; ++i) {
                ASSERT_LT(t.v[i], mesh.vertices.size());
                ASSERT_LT(t.neighbour[i], static_cast<std::int64_t>(mesh.triangles.size()));
            }
            ASSERT_LT(t.element, bundle.navElements().size());
            ASSERT_LT(t.floor, bundle.metadata().floors.size());
        }
        const rt::WifiPredictionView& wp = bundle.meshPredictions();
        for (std::uint32_t p = 0; p < wp.pointCount; ++p)
            for (std::uint32_t ap = 0; ap < wp.accessPointCount; ++ap) ASSERT_GE(wp.at(p, ap), wp.threshold);
        ASSERT_TRUE(wp.sigma.empty() || wp.sigma.size() == wp.pointCount);
        for (std::uint32_t p = 0; p < wp.sigma.size(); ++p) ASSERT_GT(wp.sigmaAt(p), 0.0);
    }
    EXPECT_GT(refused, 0);
    EXPECT_GT(accepted, 0);  // some flips only change a coordinate or a name
}

}  // namespace
}  // namespace libfloor
