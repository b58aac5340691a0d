// SPDX-License-Identifier: GPL-3.0-or-later
#include <libfloor/bundle/bundle_writer.hpp>

#include <libfloor/bundle/byte_writer.hpp>
#include <libfloor_rt/bundle_format.hpp>
#include <libfloor_rt/crc32.hpp>

#include <algorithm>

namespace libfloor {

void BundleWriter::addChunk(std::uint32_t id, std::uint32_t version, std::vector<std::byte> payload) {
    m_chunks.push_back({id, version, std::move(payload)});
}

std::vector<std::byte> BundleWriter::finish(std::string_view producer) const {
    using namespace libfloor::rt;
    const std::size_t tableOffset = sizeof(FileHeader);
    const std::size_t tableBytes = m_chunks.size() * sizeof(ChunkEntry);

    // Lay out the payloads after the table, each on the chunk alignment.
    std::vector<std::uint64_t> offsets;
    std::size_t cursor = tableOffset + tableBytes;
    for (const Chunk& chunk : m_chunks) {
        cursor = (cursor + kChunkAlignment - 1) / kChunkAlignment * kChunkAlignment;
        offsets.push_back(cursor);
        cursor += chunk.payload.size();
    }
    const std::size_t fileSize = cursor;

    ByteWriter table;
    for (std::size_t i = 0; i < m_chunks.size(); ++i) {
        const Chunk& chunk = m_chunks[i];
        table.put(chunk.id);
        table.put(chunk.version);
        table.put(offsets[i]);
        table.put(static_cast<std::uint64_t>(chunk.payload.size()));
        table.put(crc32(chunk.payload));
        table.put(std::uint32_t{0});
    }

    ByteWriter header;
    header.putString(std::string_view(kBundleMagic, sizeof kBundleMagic));
    header.put(kBundleVersionMajor);
    header.put(kBundleVersionMinor);
    header.put(static_cast<std::uint32_t>(sizeof(FileHeader)));
    header.put(static_cast<std::uint64_t>(fileSize));
    header.put(static_cast<std::uint64_t>(tableOffset));
    header.put(static_cast<std::uint32_t>(m_chunks.size()));
    header.put(crc32(table.bytes()));
    char name[16] = {};
    std::copy_n(producer.begin(), std::min<std::size_t>(producer.size(), 15), name);
    header.putString(std::string_view(name, sizeof name));
    header.put(std::uint32_t{0});
    header.put(crc32(header.bytes()));

    std::vector<std::byte> file = header.take();
    file.insert(file.end(), table.bytes().begin(), table.bytes().end());
    for (std::size_t i = 0; i < m_chunks.size(); ++i) {
        file.resize(static_cast<std::size_t>(offsets[i]), std::byte{0});
        file.insert(file.end(), m_chunks[i].payload.begin(), m_chunks[i].payload.end());
    }
    return file;
}

}  // namespace libfloor
