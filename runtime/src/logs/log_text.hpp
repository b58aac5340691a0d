// SPDX-License-Identifier: Apache-2.0
#pragma once

// Text helpers shared by the log readers (private to the runtime).

#include <libfloor_rt/logs/log_read_result.hpp>

#include "decimal_text.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <istream>
#include <string>
#include <string_view>
#include <system_error>

namespace libfloor::rt::logtext {

enum class NumberError { None, NotANumber, NotFinite };

inline NumberError parseDouble(std::string_view text, double& out) noexcept {
    while (!text.empty() && text.front() == ' ') text.remove_prefix(1);
    while (!text.empty() && text.back() == ' ') text.remove_suffix(1);
    if (!text.empty() && text.front() == '+') text.remove_prefix(1);
    if (text.empty()) return NumberError::NotANumber;
    if (!decimal::parseWhole(text, out)) return NumberError::NotANumber;
    return std::isfinite(out) ? NumberError::None : NumberError::NotFinite;
}

inline bool parseInt64(std::string_view text, std::int64_t& out) noexcept {
    while (!text.empty() && text.front() == ' ') text.remove_prefix(1);
    while (!text.empty() && text.back() == ' ') text.remove_suffix(1);
    if (!text.empty() && text.front() == '+') text.remove_prefix(1);
    if (text.empty()) return false;
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, out);
    return ec == std::errc{} && ptr == end;
}

inline bool parseInt(std::string_view text, int& out) noexcept {
    std::int64_t v = 0;
    if (!parseInt64(text, v) || v < -2147483647 || v > 2147483647) return false;
    out = static_cast<int>(v);
    return true;
}

inline LogSkipReason toSkipReason(NumberError e) noexcept {
    return e == NumberError::NotFinite ? LogSkipReason::NotFinite : LogSkipReason::NotANumber;
}

// A line cut at a separator; at most N fields are kept, `count` says how many there were.
template <std::size_t N>
struct Fields {
    std::array<std::string_view, N> at{};
    std::size_t count = 0;
};

template <std::size_t N>
Fields<N> split(std::string_view line, char separator, bool mergeRuns) {
    Fields<N> f;
    std::size_t start = 0;
    while (start <= line.size()) {
        if (mergeRuns) {
            while (start < line.size() && line[start] == separator) ++start;
            if (start == line.size()) break;
        }
        std::size_t stop = line.find(separator, start);
        if (stop == std::string_view::npos) stop = line.size();
        if (f.count < N) f.at[f.count] = line.substr(start, stop - start);
        ++f.count;
        if (stop == line.size()) break;
        start = stop + 1;
    }
    return f;
}

// Calls onLine(lineNumber, line) for every line of `text`, without the CR of CRLF endings.
template <typename OnLine>
void forEachLine(std::string_view text, OnLine&& onLine) {
    std::size_t number = 0;
    std::size_t start = 0;
    while (start < text.size()) {
        std::size_t stop = text.find('\n', start);
        if (stop == std::string_view::npos) stop = text.size();
        std::string_view line = text.substr(start, stop - start);
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        onLine(++number, line);
        start = stop + 1;
    }
}

// Reads a whole stream; false when it failed part way.
inline bool readAll(std::istream& in, std::string& out) {
    out.clear();
    std::array<char, 1 << 16> buffer{};
    while (in.read(buffer.data(), static_cast<std::streamsize>(buffer.size())) || in.gcount() > 0) {
        out.append(buffer.data(), static_cast<std::size_t>(in.gcount()));
        if (in.eof()) break;
    }
    return !in.bad();
}

// The stream and file entry points every log format shares: read everything, then parse.
template <typename Parse>
LogReadResult parseStream(std::istream& in, std::string_view sourceName, Parse&& parse) {
    std::string text;
    if (!readAll(in, text)) {
        LogReadResult r;
        r.status = LogReadStatus::ReadFailed;
        r.error = std::string(sourceName) + ": read failed";
        return r;
    }
    return parse(text, sourceName);
}

template <typename ReadStream>
LogReadResult readFile(const std::string& path, ReadStream&& readStream) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        LogReadResult r;
        r.status = LogReadStatus::CannotOpen;
        r.error = path + ": cannot open";
        return r;
    }
    return readStream(in, path);
}

}  // namespace libfloor::rt::logtext
