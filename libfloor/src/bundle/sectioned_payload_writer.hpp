// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Builds a sectioned chunk payload (libfloor_rt/bundle_records.hpp): fixed-size record arrays
// plus one string table, each string stored once. Little-endian whatever the host.

#include <libfloor/bundle/byte_writer.hpp>
#include <libfloor_rt/bundle_records.hpp>

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace libfloor {

class SectionedPayloadWriter {
public:
    // Adds the string once and writes its reference (offset, length) into `out`.
    void putString(ByteWriter& out, std::string_view text);

    // Appends a section of `count` records of `recordSize` bytes (records.size() must equal
    // count * recordSize). Sections are numbered in the order they are added; the string table
    // becomes the last one.
    void addSection(std::uint32_t count, std::uint32_t recordSize, const ByteWriter& records);

    std::vector<std::byte> finish() const;

private:
    struct Section {
        std::uint32_t count;
        std::uint32_t recordSize;
        std::vector<std::byte> bytes;
    };
    std::vector<Section> m_sections;
    std::map<std::string, std::uint32_t, std::less<>> m_stringOffsets;
    std::vector<std::byte> m_strings;
};

}  // namespace libfloor
