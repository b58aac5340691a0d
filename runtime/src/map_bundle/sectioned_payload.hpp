// SPDX-License-Identifier: Apache-2.0
#pragma once

// Bounds-checked access to a sectioned chunk payload (libfloor_rt/bundle_records.hpp): the
// section table, records copied out or viewed in place, and strings with a copy budget so that
// no input can make the reader allocate more than a small multiple of the file's size.

#include <libfloor_rt/bundle_records.hpp>
#include <libfloor_rt/status.hpp>

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <vector>

namespace libfloor::rt::detail {

// The outcome of decoding one chunk: Ok, or a status and what is wrong.
struct DecodeResult {
    Status status = Status::Ok;
    std::string detail;
    bool ok() const noexcept { return status == Status::Ok; }
};

DecodeResult decodeFailure(Status status, std::string detail);

class SectionedPayload {
public:
    // Checks the section table: every section inside the payload and 8-byte aligned, at least
    // `minimumSections` of them.
    DecodeResult open(std::span<const std::byte> payload, std::uint32_t minimumSections);

    std::uint32_t count(std::uint32_t section) const noexcept { return m_sections[section].count; }

    // Records of a table copied at open: recordSize must be at least sizeof(T).
    template <typename T>
    DecodeResult records(std::uint32_t section, const char* what, std::vector<T>& out) const {
        const SectionEntry& entry = m_sections[section];
        if (entry.recordSize < sizeof(T))
            return decodeFailure(Status::InconsistentIndices, std::string(what) + ": records of " +
                                                                  std::to_string(entry.recordSize) + " bytes, expected at least " +
                                                                  std::to_string(sizeof(T)));
        out.resize(entry.count);
        for (std::uint32_t i = 0; i < entry.count; ++i)
            std::memcpy(&out[i], m_payload.data() + entry.offset + std::size_t{i} * entry.recordSize, sizeof(T));
        return {};
    }

    // An array used in place: recordSize must be exactly sizeof(T).
    template <typename T>
    DecodeResult inPlace(std::uint32_t section, const char* what, std::span<const T>& out) const {
        const SectionEntry& entry = m_sections[section];
        if (entry.recordSize != sizeof(T))
            return decodeFailure(Status::InconsistentIndices, std::string(what) + ": records of " +
                                                                  std::to_string(entry.recordSize) + " bytes, expected " +
                                                                  std::to_string(sizeof(T)));
        if (reinterpret_cast<std::uintptr_t>(m_payload.data() + entry.offset) % alignof(T) != 0)
            return decodeFailure(Status::Misaligned, std::string(what) + " is not aligned");
        out = {reinterpret_cast<const T*>(m_payload.data() + entry.offset), entry.count};
        return {};
    }

    // The last section holds the strings.
    bool string(StringRef ref, std::string& out);
    // `what` names the record for the message: "floor 3 id".
    DecodeResult readString(StringRef ref, const std::string& what, std::string& out);

private:
    std::span<const std::byte> m_payload;
    std::vector<SectionEntry> m_sections;
    std::span<const std::byte> m_strings;
    std::uint64_t m_stringBudget = 0;
};

}  // namespace libfloor::rt::detail
