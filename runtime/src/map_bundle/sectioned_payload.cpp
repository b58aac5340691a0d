// SPDX-License-Identifier: Apache-2.0
#include "map_bundle/sectioned_payload.hpp"

namespace libfloor::rt::detail {

DecodeResult decodeFailure(Status status, std::string detail) { return {status, std::move(detail)}; }

DecodeResult SectionedPayload::open(std::span<const std::byte> payload, std::uint32_t minimumSections) {
    m_payload = payload;
    m_sections.clear();
    if (payload.size() < 8) return decodeFailure(Status::Truncated, "payload of " + std::to_string(payload.size()) + " bytes has no section table");
    std::uint32_t sectionCount = 0;
    std::memcpy(&sectionCount, payload.data(), 4);
    if (sectionCount < minimumSections)
        return decodeFailure(Status::InconsistentIndices, std::to_string(sectionCount) + " sections, expected at least " +
                                                              std::to_string(minimumSections));
    const std::uint64_t tableEnd = 8 + std::uint64_t{sectionCount} * sizeof(SectionEntry);
    if (tableEnd > payload.size())
        return decodeFailure(Status::Truncated, "section table of " + std::to_string(sectionCount) + " entries does not fit");
    m_sections.resize(sectionCount);
    for (std::uint32_t i = 0; i < sectionCount; ++i) {
        SectionEntry& entry = m_sections[i];
        std::memcpy(&entry, payload.data() + 8 + std::size_t{i} * sizeof(SectionEntry), sizeof entry);
        if (entry.offset % 8 != 0) return decodeFailure(Status::Misaligned, "section " + std::to_string(i) + " is not 8-byte aligned");
        const std::uint64_t bytes = std::uint64_t{entry.count} * entry.recordSize;
        if (entry.recordSize == 0 || entry.offset < tableEnd || entry.offset > payload.size() || bytes > payload.size() - entry.offset)
            return decodeFailure(Status::Truncated, "section " + std::to_string(i) + " (" + std::to_string(entry.count) + " records of " +
                                                        std::to_string(entry.recordSize) + " bytes at " + std::to_string(entry.offset) +
                                                        ") lies outside the payload");
    }
    const SectionEntry& strings = m_sections.back();
    m_strings = payload.subspan(strings.offset, std::size_t{strings.count} * strings.recordSize);
    // Each string may be referenced several times (the writer stores it once), so copies may
    // exceed the section; this bound keeps them linear in the payload's size.
    m_stringBudget = 8 * std::uint64_t{payload.size()} + (1u << 20);
    return {};
}

bool SectionedPayload::string(StringRef ref, std::string& out) {
    if (ref.offset > m_strings.size() || ref.length > m_strings.size() - ref.offset) return false;
    if (ref.length > m_stringBudget) return false;
    m_stringBudget -= ref.length;
    out.assign(reinterpret_cast<const char*>(m_strings.data() + ref.offset), ref.length);
    return true;
}

DecodeResult SectionedPayload::readString(StringRef ref, const std::string& what, std::string& out) {
    if (string(ref, out)) return {};
    return decodeFailure(Status::InconsistentIndices, what + ": string at " + std::to_string(ref.offset) + " of " +
                                                          std::to_string(ref.length) + " bytes lies outside the " +
                                                          std::to_string(m_strings.size()) + "-byte string table");
}

}  // namespace libfloor::rt::detail
