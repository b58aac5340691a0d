// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Text -> JSON value, with the checks nlohmann's parser leaves to us: duplicate keys (the
// parser would keep only the last one, silently losing data), a nesting limit, and positions
// for syntax errors.

#include <libfloor/diagnostics.hpp>

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace libfloor {

// Objects keep their keys sorted (std::map): lookups stay logarithmic on hostile documents
// with huge objects, and the reader never depends on the order of keys in the input.
using JsonDocument = nlohmann::json;

// Deeper than any floorplan needs; keeps hostile input from exhausting the stack.
inline constexpr int kMaxJsonDepth = 128;

struct ParsedJson {
    std::optional<JsonDocument> document;  // unset when the text is not a valid JSON document
    std::vector<Diagnostic> diagnostics;
};

ParsedJson parseJsonDocument(std::string_view text);

// 1-based line and column (in characters, not bytes) of the byte at `offset`.
struct TextPosition {
    int line = 1;
    int column = 1;
};
TextPosition textPositionAt(std::string_view text, std::size_t offset);

// RFC 6901 escaping of one reference token ("~" -> "~0", "/" -> "~1").
std::string escapePointerToken(std::string_view token);

}  // namespace libfloor
