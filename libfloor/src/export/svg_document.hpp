// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Writing SVG text: locale-independent fixed-precision numbers, XML escaping that also repairs
// broken UTF-8, and a small element writer that keeps the nesting and indentation right.

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace libfloor {

// Up to two decimals, trailing zeros removed, never "-0" ("12.5", "-3", "0.05").
std::string formatNumber(double value);

// Text and attribute content: & < > " ' escaped, characters XML forbids (controls other than
// tab and newline, U+FFFE/U+FFFF) and invalid UTF-8 replaced by U+FFFD; valid UTF-8 is kept.
std::string escapeXml(std::string_view text);

using SvgAttributes = std::vector<std::pair<std::string_view, std::string>>;

class SvgDocument {
public:
    SvgDocument(double width, double height);

    void beginGroup(const SvgAttributes& attributes);
    void endGroup();
    // A self-closing element: <name a="..."/>. Values are escaped here.
    void element(std::string_view name, const SvgAttributes& attributes);
    // An element holding text: <name a="...">content</name>.
    void textElement(std::string_view name, const SvgAttributes& attributes, std::string_view content);
    // Well-formed markup written by this project (pattern and mask definitions).
    void markup(std::string_view text);

    // Closes every open group and the document; the result ends with a newline.
    std::string finish();

private:
    void indent();
    void writeAttributes(const SvgAttributes& attributes);

    std::string m_text;
    int m_depth = 1;
};

}  // namespace libfloor
