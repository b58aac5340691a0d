// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Little-endian payload building for bundle chunks, independent of the host's byte order.

#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <string_view>
#include <type_traits>
#include <vector>

namespace libfloor {

class ByteWriter {
public:
    template <typename T>
        requires std::is_integral_v<T>
    void put(T value) {
        using U = std::make_unsigned_t<T>;
        auto bits = static_cast<U>(value);
        for (std::size_t i = 0; i < sizeof(U); ++i) {
            m_bytes.push_back(static_cast<std::byte>(bits & 0xFFu));
            if constexpr (sizeof(U) > 1) bits = static_cast<U>(bits >> 8);
        }
    }
    void put(float value) { put(std::bit_cast<std::uint32_t>(value)); }
    void put(double value) { put(std::bit_cast<std::uint64_t>(value)); }

    void putBytes(std::span<const std::byte> bytes) { m_bytes.insert(m_bytes.end(), bytes.begin(), bytes.end()); }
    void putString(std::string_view text) {
        for (char c : text) m_bytes.push_back(static_cast<std::byte>(c));
    }
    // Zero bytes up to the next multiple of `alignment` (a power of two).
    void alignTo(std::size_t alignment) {
        while (m_bytes.size() % alignment != 0) m_bytes.push_back(std::byte{0});
    }
    // Overwrites 4 bytes written earlier (e.g. a count known only later).
    void patchU32(std::size_t offset, std::uint32_t value) {
        for (std::size_t i = 0; i < 4; ++i) m_bytes[offset + i] = static_cast<std::byte>((value >> (8 * i)) & 0xFFu);
    }

    std::size_t size() const { return m_bytes.size(); }
    const std::vector<std::byte>& bytes() const { return m_bytes; }
    std::vector<std::byte> take() { return std::move(m_bytes); }

private:
    std::vector<std::byte> m_bytes;
};

}  // namespace libfloor
