// SPDX-License-Identifier: GPL-3.0-or-later
#include <libfloor/io/svg_document.hpp>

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

SvgDocument::SvgDocument(SvgAttributes root, SvgDocumentOptions options)
    : m_root(std::move(root)), m_options(options) {}

void SvgDocument::setRoot(SvgAttributes root) { m_root = std::move(root); }

void SvgDocument::indent() {
    if (m_options.layout == SvgLayout::Indented) m_body.append(static_cast<std::size_t>(2 * m_depth), ' ');
}

void SvgDocument::writeAttributes(std::string& out, const SvgAttributes& attributes) const {
    for (const auto& [name, value] : attributes) {
        out += ' ';
        out += name;
        out += "=\"";
        out += escapeXml(value);
        out += '"';
    }
}

void SvgDocument::beginGroup(const SvgAttributes& attributes) {
    indent();
    m_body += "<g";
    writeAttributes(m_body, attributes);
    m_body += ">\n";
    ++m_depth;
}

void SvgDocument::endGroup() {
    if (m_depth <= 1) return;
    --m_depth;
    indent();
    m_body += "</g>\n";
}

void SvgDocument::element(std::string_view name, const SvgAttributes& attributes) {
    indent();
    m_body += '<';
    m_body += name;
    writeAttributes(m_body, attributes);
    m_body += "/>\n";
}

void SvgDocument::textElement(std::string_view name, const SvgAttributes& attributes, std::string_view content) {
    indent();
    m_body += '<';
    m_body += name;
    writeAttributes(m_body, attributes);
    m_body += '>';
    m_body += escapeXml(content);
    m_body += "</";
    m_body += name;
    m_body += ">\n";
}

void SvgDocument::markup(std::string_view text) {
    indent();
    m_body += text;
    m_body += '\n';
}

std::string SvgDocument::finish() {
    while (m_depth > 1) endGroup();
    std::string text;
    if (m_options.xmlDeclaration) text += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    text += "<svg xmlns=\"http://www.w3.org/2000/svg\"";
    writeAttributes(text, m_root);
    if (m_body.empty()) return text + "/>\n";
    text += ">\n";
    text += m_body;
    text += "</svg>\n";
    m_body.clear();
    return text;
}

}  // namespace libfloor
