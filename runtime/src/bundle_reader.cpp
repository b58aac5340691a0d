// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/bundle_reader.hpp>

#include <libfloor_rt/crc32.hpp>

#include <cstdio>
#include <cstring>
#include <limits>

#if defined(__unix__) || defined(__APPLE__)
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>
#define LIBFLOOR_RT_HAVE_MMAP 1
#endif

namespace libfloor::rt {
namespace {

std::string hex(std::uint32_t value) {
    char text[16];
    std::snprintf(text, sizeof text, "0x%08x", value);
    return text;
}

}  // namespace

Status BundleReader::fail(Status status, std::string detail) noexcept {
    m_chunks.clear();
    m_header = FileHeader{};
    m_detail = std::move(detail);
    return status;
}

Status BundleReader::open(std::span<const std::byte> bytes) noexcept {
    try {
        m_chunks.clear();
        m_detail.clear();
        if (reinterpret_cast<std::uintptr_t>(bytes.data()) % kBundleAlignment != 0)
            return fail(Status::Misaligned, "bundle bytes do not start on an 8-byte boundary");
        if (bytes.size() < sizeof(FileHeader)) {
            if (bytes.size() >= sizeof kBundleMagic && std::memcmp(bytes.data(), kBundleMagic, sizeof kBundleMagic) != 0)
                return fail(Status::BadMagic, "not a floor bundle (magic bytes differ)");
            return fail(Status::Truncated, "file of " + std::to_string(bytes.size()) + " bytes is shorter than the 64-byte header");
        }
        FileHeader header;
        std::memcpy(&header, bytes.data(), sizeof header);
        if (std::memcmp(header.magic, kBundleMagic, sizeof kBundleMagic) != 0)
            return fail(Status::BadMagic, "not a floor bundle (magic bytes differ)");
        const std::uint32_t headerCrc = crc32(bytes.first(offsetof(FileHeader, headerCrc)));
        if (headerCrc != header.headerCrc)
            return fail(Status::ChecksumMismatch, "header checksum " + hex(headerCrc) + " != stored " + hex(header.headerCrc));
        if (header.versionMajor > kBundleVersionMajor)
            return fail(Status::VersionTooNew, "format version " + std::to_string(header.versionMajor) + "." +
                                                   std::to_string(header.versionMinor) + " is newer than this reader's " +
                                                   std::to_string(kBundleVersionMajor) + ".x");
        if (header.headerSize < sizeof(FileHeader) || header.headerSize > bytes.size())
            return fail(Status::InconsistentIndices, "header size " + std::to_string(header.headerSize) + " is invalid");
        if (header.fileSize > bytes.size())
            return fail(Status::Truncated, "file has " + std::to_string(bytes.size()) + " bytes, header says " +
                                               std::to_string(header.fileSize));
        if (header.fileSize < bytes.size())
            return fail(Status::InconsistentIndices, "file has " + std::to_string(bytes.size()) +
                                                         " bytes, more than the header's " + std::to_string(header.fileSize));
        const std::uint64_t tableBytes = std::uint64_t{header.chunkCount} * sizeof(ChunkEntry);
        if (header.chunkTableOffset < header.headerSize || header.chunkTableOffset > bytes.size() ||
            tableBytes > bytes.size() - header.chunkTableOffset)
            return fail(Status::Truncated, "chunk table of " + std::to_string(header.chunkCount) + " entries does not fit in the file");
        if (header.chunkTableOffset % kBundleAlignment != 0)
            return fail(Status::Misaligned, "chunk table is not 8-byte aligned");
        const auto table = bytes.subspan(static_cast<std::size_t>(header.chunkTableOffset), static_cast<std::size_t>(tableBytes));
        const std::uint32_t tableCrc = crc32(table);
        if (tableCrc != header.chunkTableCrc)
            return fail(Status::ChecksumMismatch, "chunk table checksum " + hex(tableCrc) + " != stored " + hex(header.chunkTableCrc));

        std::vector<ChunkView> chunks;
        chunks.reserve(header.chunkCount);
        for (std::uint32_t i = 0; i < header.chunkCount; ++i) {
            ChunkEntry entry;
            std::memcpy(&entry, table.data() + std::size_t{i} * sizeof(ChunkEntry), sizeof entry);
            const std::string name = "chunk " + std::to_string(i) + " (" + std::string(fourccText(entry.id).view()) + ")";
            if (entry.offset % kChunkAlignment != 0)
                return fail(Status::Misaligned, name + " starts at " + std::to_string(entry.offset) + ", not a multiple of " +
                                                    std::to_string(kChunkAlignment));
            if (entry.offset < header.chunkTableOffset + tableBytes || entry.offset > bytes.size() ||
                entry.size > bytes.size() - entry.offset)
                return fail(Status::Truncated, name + " at " + std::to_string(entry.offset) + " with " + std::to_string(entry.size) +
                                                   " bytes lies outside the file");
            const auto payload = bytes.subspan(static_cast<std::size_t>(entry.offset), static_cast<std::size_t>(entry.size));
            const std::uint32_t crc = crc32(payload);
            if (crc != entry.crc)
                return fail(Status::ChecksumMismatch, name + " checksum " + hex(crc) + " != stored " + hex(entry.crc));
            chunks.push_back({entry.id, entry.version, payload});
        }
        m_header = header;
        m_chunks = std::move(chunks);
        return Status::Ok;
    } catch (...) {
        return fail(Status::IoError, "out of memory while reading the chunk table");
    }
}

const ChunkView* BundleReader::find(std::uint32_t id) const noexcept {
    for (const ChunkView& chunk : m_chunks)
        if (chunk.id == id) return &chunk;
    return nullptr;
}

// ------------------------------------------------------------------ BundleFile

BundleFile::~BundleFile() { release(); }

BundleFile::BundleFile(BundleFile&& other) noexcept { *this = std::move(other); }

BundleFile& BundleFile::operator=(BundleFile&& other) noexcept {
    if (this != &other) {
        release();
        m_data = other.m_data;
        m_size = other.m_size;
        m_mapped = other.m_mapped;
        m_buffer = std::move(other.m_buffer);
        if (!m_mapped && !m_buffer.empty()) m_data = reinterpret_cast<const std::byte*>(m_buffer.data());
        other.m_data = nullptr;
        other.m_size = 0;
        other.m_mapped = false;
    }
    return *this;
}

void BundleFile::release() noexcept {
#ifdef LIBFLOOR_RT_HAVE_MMAP
    if (m_mapped && m_data != nullptr) munmap(const_cast<std::byte*>(m_data), m_size);
#endif
    m_data = nullptr;
    m_size = 0;
    m_mapped = false;
    m_buffer.clear();
    m_buffer.shrink_to_fit();
}

Status BundleFile::open(const std::string& path) noexcept {
    release();
#ifdef LIBFLOOR_RT_HAVE_MMAP
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) return Status::IoError;
    struct stat st{};
    if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        ::close(fd);
        return Status::IoError;
    }
    const auto size = static_cast<std::size_t>(st.st_size);
    if (size == 0) {  // mmap refuses empty files; an empty bundle is simply truncated
        ::close(fd);
        m_buffer.assign(1, 0);
        m_data = reinterpret_cast<const std::byte*>(m_buffer.data());
        m_size = 0;
        return Status::Ok;
    }
    void* mapped = mmap(nullptr, size, PROT_READ, MAP_PRIVATE, fd, 0);
    ::close(fd);
    if (mapped == MAP_FAILED) return Status::IoError;
    m_data = static_cast<const std::byte*>(mapped);
    m_size = size;
    m_mapped = true;
    return Status::Ok;
#else
    try {
        std::FILE* file = std::fopen(path.c_str(), "rb");
        if (file == nullptr) return Status::IoError;
        std::fseek(file, 0, SEEK_END);
        const long end = std::ftell(file);
        std::fseek(file, 0, SEEK_SET);
        if (end < 0) {
            std::fclose(file);
            return Status::IoError;
        }
        const auto size = static_cast<std::size_t>(end);
        m_buffer.assign(size / sizeof(std::uint64_t) + 1, 0);
        const std::size_t got = std::fread(m_buffer.data(), 1, size, file);
        std::fclose(file);
        if (got != size) {
            release();
            return Status::IoError;
        }
        m_data = reinterpret_cast<const std::byte*>(m_buffer.data());
        m_size = size;
        return Status::Ok;
    } catch (...) {
        release();
        return Status::IoError;
    }
#endif
}

}  // namespace libfloor::rt
