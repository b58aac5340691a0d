// SPDX-License-Identifier: GPL-3.0-or-later
#include "sectioned_payload_writer.hpp"

#include <stdexcept>

namespace libfloor {

void SectionedPayloadWriter::putString(ByteWriter& out, std::string_view text) {
    auto found = m_stringOffsets.find(text);
    if (found == m_stringOffsets.end()) {
        const auto offset = static_cast<std::uint32_t>(m_strings.size());
        for (char c : text) m_strings.push_back(static_cast<std::byte>(c));
        found = m_stringOffsets.emplace(std::string(text), offset).first;
    }
    out.put(found->second);
    out.put(static_cast<std::uint32_t>(text.size()));
}

void SectionedPayloadWriter::addSection(std::uint32_t count, std::uint32_t recordSize, const ByteWriter& records) {
    if (records.size() != std::size_t{count} * recordSize)
        throw std::logic_error("section of " + std::to_string(count) + " records of " + std::to_string(recordSize) +
                               " bytes holds " + std::to_string(records.size()) + " bytes");
    m_sections.push_back({count, recordSize, records.bytes()});
}

std::vector<std::byte> SectionedPayloadWriter::finish() const {
    const auto sectionCount = static_cast<std::uint32_t>(m_sections.size() + 1);
    const std::size_t tableEnd = 8 + std::size_t{sectionCount} * sizeof(rt::SectionEntry);
    auto align8 = [](std::size_t n) { return (n + 7) / 8 * 8; };

    std::vector<std::uint32_t> offsets;
    std::size_t cursor = align8(tableEnd);
    for (const Section& section : m_sections) {
        offsets.push_back(static_cast<std::uint32_t>(cursor));
        cursor = align8(cursor + section.bytes.size());
    }
    offsets.push_back(static_cast<std::uint32_t>(cursor));

    ByteWriter out;
    out.put(sectionCount);
    out.put(std::uint32_t{0});
    for (std::size_t i = 0; i < m_sections.size(); ++i) {
        out.put(offsets[i]);
        out.put(m_sections[i].count);
        out.put(m_sections[i].recordSize);
        out.put(std::uint32_t{0});
    }
    out.put(offsets.back());
    out.put(static_cast<std::uint32_t>(m_strings.size()));
    out.put(std::uint32_t{1});
    out.put(std::uint32_t{0});
    for (std::size_t i = 0; i < m_sections.size(); ++i) {
        out.alignTo(8);
        out.putBytes(m_sections[i].bytes);
    }
    out.alignTo(8);
    out.putBytes(m_strings);
    return out.take();
}

}  // namespace libfloor
