// SPDX-License-Identifier: GPL-3.0-or-later
#include "svg_document.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>

namespace libfloor {
namespace {

constexpr std::string_view kReplacement = "\xEF\xBF\xBD";  // U+FFFD

void appendCodePoint(std::string& out, std::uint32_t c, std::string_view original) {
    switch (c) {
        case '&': out += "&amp;"; return;
        case '<': out += "&lt;"; return;
        case '>': out += "&gt;"; return;
        case '"': out += "&quot;"; return;
        case '\'': out += "&apos;"; return;
        case '\t': out += "&#9;"; return;
        case '\n': out += "&#10;"; return;
        case '\r': out += "&#13;"; return;
        default: break;
    }
    if (c < 0x20 || c == 0xFFFE || c == 0xFFFF) {
        out += kReplacement;
        return;
    }
    out += original;
}

// Length of the UTF-8 sequence starting at text[i] and its code point; 0 when malformed
// (overlong forms, surrogates and values past U+10FFFF included).
std::size_t decodeUtf8(std::string_view text, std::size_t i, std::uint32_t& codePoint) {
    const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
    const unsigned char lead = byte(i);
    std::size_t length = 0;
    std::uint32_t minimum = 0;
    if (lead < 0x80) { codePoint = lead; return 1; }
    if ((lead & 0xE0) == 0xC0) { length = 2; codePoint = lead & 0x1Fu; minimum = 0x80; }
    else if ((lead & 0xF0) == 0xE0) { length = 3; codePoint = lead & 0x0Fu; minimum = 0x800; }
    else if ((lead & 0xF8) == 0xF0) { length = 4; codePoint = lead & 0x07u; minimum = 0x10000; }
    else return 0;
    if (i + length > text.size()) return 0;
    for (std::size_t k = 1; k < length; ++k) {
        if ((byte(i + k) & 0xC0) != 0x80) return 0;
        codePoint = (codePoint << 6) | (byte(i + k) & 0x3Fu);
    }
    if (codePoint < minimum || codePoint > 0x10FFFF || (codePoint >= 0xD800 && codePoint <= 0xDFFF)) return 0;
    return length;
}

}  // namespace

std::string formatNumber(double value) {
    if (!std::isfinite(value)) return "0";
    char buffer[64];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed, 2);
    std::string text(buffer, result.ptr);
    while (!text.empty() && text.back() == '0') text.pop_back();
    if (!text.empty() && text.back() == '.') text.pop_back();
    if (text == "-0" || text.empty()) return "0";
    return text;
}

std::string escapeXml(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for (std::size_t i = 0; i < text.size();) {
        std::uint32_t codePoint = 0;
        const std::size_t length = decodeUtf8(text, i, codePoint);
        if (length == 0) {
            out += kReplacement;
            ++i;
            continue;
        }
        appendCodePoint(out, codePoint, text.substr(i, length));
        i += length;
    }
    return out;
}

SvgDocument::SvgDocument(double width, double height) {
    const std::string w = formatNumber(width);
    const std::string h = formatNumber(height);
    m_text = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
             "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + w + "\" height=\"" + h +
             "\" viewBox=\"0 0 " + w + " " + h + "\" font-family=\"sans-serif\">\n";
}

void SvgDocument::indent() { m_text.append(static_cast<std::size_t>(2 * m_depth), ' '); }

void SvgDocument::writeAttributes(const SvgAttributes& attributes) {
    for (const auto& [name, value] : attributes) {
        m_text += ' ';
        m_text += name;
        m_text += "=\"";
        m_text += escapeXml(value);
        m_text += '"';
    }
}

void SvgDocument::beginGroup(const SvgAttributes& attributes) {
    indent();
    m_text += "<g";
    writeAttributes(attributes);
    m_text += ">\n";
    ++m_depth;
}

void SvgDocument::endGroup() {
    if (m_depth <= 1) return;
    --m_depth;
    indent();
    m_text += "</g>\n";
}

void SvgDocument::element(std::string_view name, const SvgAttributes& attributes) {
    indent();
    m_text += '<';
    m_text += name;
    writeAttributes(attributes);
    m_text += "/>\n";
}

void SvgDocument::textElement(std::string_view name, const SvgAttributes& attributes,
                              std::string_view content) {
    indent();
    m_text += '<';
    m_text += name;
    writeAttributes(attributes);
    m_text += '>';
    m_text += escapeXml(content);
    m_text += "</";
    m_text += name;
    m_text += ">\n";
}

void SvgDocument::markup(std::string_view text) {
    indent();
    m_text += text;
    m_text += '\n';
}

std::string SvgDocument::finish() {
    while (m_depth > 1) endGroup();
    m_text += "</svg>\n";
    return std::move(m_text);
}

}  // namespace libfloor
