// SPDX-License-Identifier: GPL-3.0-or-later
#include "nav/nav_svg_legend.hpp"

#include <libfloor/io/number_format.hpp>

#include <algorithm>

namespace libfloor::detail {
namespace {

constexpr double kFontSize = 12.0;
constexpr double kCharWidth = 0.6 * kFontSize;  // sans-serif average; labels are short
constexpr double kLineHeight = 18.0;
constexpr double kSwatch = 11.0;
constexpr double kPadding = 8.0;

// UTF-8 code points, so that "↕" counts once.
double textWidth(const std::string& text, double charWidth) {
    std::size_t points = 0;
    for (unsigned char c : text) points += (c & 0xC0) != 0x80;
    return static_cast<double>(points) * charWidth;
}

}  // namespace

std::string svgNumber(double value) { return formatNumber(value, 2); }

double svgCaption(SvgDocument& svg, const std::string& title, const std::vector<LegendEntry>& entries, double top, double width) {
    const auto number = svgNumber;
    double y = top + kLineHeight;
    svg.textElement("text", {{"x", number(kPadding)}, {"y", number(y - 4)}, {"font-family", "sans-serif"}, {"font-size", "13"}}, title);
    double x = kPadding;
    y += kLineHeight;
    for (const LegendEntry& entry : entries) {
        const double needed = kSwatch + 4 + textWidth(entry.label, kCharWidth) + 14;
        if (x > kPadding && x + needed > width - kPadding) {
            x = kPadding;
            y += kLineHeight;
        }
        const double swatchTop = y - kSwatch - 3;
        if (entry.ring)
            svg.element("circle", {{"cx", number(x + kSwatch / 2)}, {"cy", number(swatchTop + kSwatch / 2)}, {"r", number(kSwatch / 2 - 1)},
                                   {"fill", entry.colour}, {"stroke", "#000000"}, {"stroke-width", "1.5"}});
        else
            svg.element("rect", {{"x", number(x)}, {"y", number(swatchTop)}, {"width", number(kSwatch)}, {"height", number(kSwatch)},
                                 {"fill", entry.colour}, {"stroke", "#555555"}, {"stroke-width", "0.5"}});
        svg.textElement("text", {{"x", number(x + kSwatch + 4)}, {"y", number(y - 4)}, {"font-family", "sans-serif"},
                                 {"font-size", number(kFontSize)}},
                        entry.label);
        x += needed;
    }
    return y - top + kPadding;
}

void svgLabel(SvgDocument& svg, const std::string& text, double x, double y, double width, const std::string& colour) {
    const double half = textWidth(text, 0.6 * 11.0) / 2.0 + 2.0;
    const double clamped = half * 2 >= width ? width / 2 : std::clamp(x, half, width - half);
    svg.textElement("text", {{"x", svgNumber(clamped)}, {"y", svgNumber(y)}, {"font-family", "sans-serif"}, {"font-size", "11"},
                             {"text-anchor", "middle"}, {"fill", colour}, {"stroke", "#ffffff"}, {"stroke-width", "3"},
                             {"paint-order", "stroke"}},
                    text);
}

}  // namespace libfloor::detail
