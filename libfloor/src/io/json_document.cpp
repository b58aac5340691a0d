// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/json_document.hpp"

#include <set>

namespace libfloor {
namespace {

// Follows the parser's callbacks to know where it is: the JSON pointer of the value being read
// and the nearest enclosing "id", for errors the parser itself raises (number overflow).
class ParsePosition {
public:
    bool onEvent(int depth, nlohmann::json::parse_event_t event, const JsonDocument& parsed) {
        using Event = nlohmann::json::parse_event_t;
        switch (event) {
        case Event::object_start:
        case Event::array_start:
            if (depth > kMaxJsonDepth) throw TooDeep{};
            m_frames.push_back(Frame{event == Event::array_start, 0, {}, {}, {}});
            break;
        case Event::key: {
            Frame& frame = m_frames.back();
            frame.key = parsed.get<std::string>();
            // Only the first ones: a hostile file could repeat a key a million times.
            if (!frame.keys.insert(frame.key).second && m_duplicates.size() < 100)
                m_duplicates.push_back({pointer(), enclosingId()});
            break;
        }
        case Event::value:
            if (!m_frames.empty() && !m_frames.back().isArray && m_frames.back().key == "id" &&
                parsed.is_string())
                m_frames.back().id = parsed.get<std::string>();
            advance();
            break;
        case Event::object_end:
        case Event::array_end:
            m_frames.pop_back();
            advance();
            break;
        }
        return true;
    }

    // Pointer of the value currently being read.
    std::string pointer() const {
        std::string out;
        for (const Frame& frame : m_frames)
            out += '/' + (frame.isArray ? std::to_string(frame.index) : escapePointerToken(frame.key));
        return out;
    }

    std::string enclosingId() const {
        for (auto it = m_frames.rbegin(); it != m_frames.rend(); ++it)
            if (!it->id.empty()) return it->id;
        return {};
    }

    struct Duplicate {
        std::string pointer;
        std::string elementId;
    };
    const std::vector<Duplicate>& duplicates() const { return m_duplicates; }

    struct TooDeep {};

private:
    struct Frame {
        bool isArray = false;
        std::size_t index = 0;  // arrays: index of the element being read
        std::string key;        // objects: key of the member being read
        std::string id;         // objects: the value of "id" once read
        std::set<std::string> keys;
    };

    void advance() {
        if (!m_frames.empty() && m_frames.back().isArray) ++m_frames.back().index;
    }

    std::vector<Frame> m_frames;
    std::vector<Duplicate> m_duplicates;
};

Diagnostic syntaxError(std::string message) {
    Diagnostic d;
    d.code = "json-syntax";
    d.message = std::move(message);
    return d;
}

// nlohmann's what() starts with "[json.exception.parse_error.101] parse error at line 1,
// column 8: "; the position is ours (in characters), so keep only the reason.
std::string parseErrorReason(const std::string& what) {
    const std::size_t colon = what.find(": ");
    return colon == std::string::npos ? what : what.substr(colon + 2);
}

}  // namespace

ParsedJson parseJsonDocument(std::string_view text) {
    ParsedJson result;
    ParsePosition position;
    try {
        JsonDocument document = JsonDocument::parse(
            text.begin(), text.end(),
            [&position](int depth, nlohmann::json::parse_event_t event, JsonDocument& parsed) {
                return position.onEvent(depth, event, parsed);
            });
        for (const auto& duplicate : position.duplicates()) {
            Diagnostic d;
            d.code = "schema";
            d.pointer = duplicate.pointer;
            d.elementId = duplicate.elementId;
            d.message = "the key appears more than once in its object";
            d.hint = "keep one of the values; a JSON object may not repeat a key";
            result.diagnostics.push_back(std::move(d));
        }
        if (!result.diagnostics.empty()) return result;
        result.document = std::move(document);
    } catch (const nlohmann::json::parse_error& error) {
        Diagnostic d = syntaxError(parseErrorReason(error.what()));
        const std::size_t offset = error.byte > 0 ? error.byte - 1 : 0;
        const TextPosition at = textPositionAt(text, offset);
        d.line = at.line;
        d.column = at.column;
        d.hint = "the file is not valid JSON; fix the text at this position";
        result.diagnostics.push_back(std::move(d));
    } catch (const nlohmann::json::out_of_range&) {
        // The only range error the parser raises: a number literal beyond double (1e999).
        Diagnostic d;
        d.code = "schema";
        d.pointer = position.pointer();
        d.elementId = position.enclosingId();
        d.message = "the number is too large to be represented (it is not a finite double)";
        d.hint = "write a finite number";
        result.diagnostics.push_back(std::move(d));
    } catch (const ParsePosition::TooDeep&) {
        Diagnostic d = syntaxError("arrays and objects are nested more than " +
                                   std::to_string(kMaxJsonDepth) + " levels deep");
        d.pointer = position.pointer();
        d.hint = "a floorplan never nests this deep; the file is probably damaged";
        result.diagnostics.push_back(std::move(d));
    } catch (const std::exception& error) {
        result.diagnostics.push_back(syntaxError(std::string("cannot parse the document: ") + error.what()));
    }
    return result;
}

TextPosition textPositionAt(std::string_view text, std::size_t offset) {
    TextPosition at;
    const std::size_t end = std::min(offset, text.size());
    for (std::size_t i = 0; i < end; ++i) {
        const auto byte = static_cast<unsigned char>(text[i]);
        if (byte == '\n') {
            ++at.line;
            at.column = 1;
        } else if ((byte & 0xC0) != 0x80) {  // not a UTF-8 continuation byte
            ++at.column;
        }
    }
    return at;
}

std::string escapePointerToken(std::string_view token) {
    std::string out;
    out.reserve(token.size());
    for (char c : token) {
        if (c == '~') out += "~0";
        else if (c == '/') out += "~1";
        else out += c;
    }
    return out;
}

}  // namespace libfloor
