// SPDX-License-Identifier: GPL-3.0-or-later
#include "nav/nav_svg_legend.hpp"

#include <algorithm>
#include <cstdio>

namespace libfloor::detail {
namespace {

constexpr double kFontSize = 12.0;
constexpr double kCharWidth = 0.6 * kFontSize;  // sans-serif average; labels are short
constexpr double kLineHeight = 18.0;
constexpr double kSwatch = 11.0;
constexpr double kPadding = 8.0;

std::string number(double v) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.2f", v);
    return buffer;
}

// UTF-8 code points, so that "↕" counts once.
double textWidth(const std::string& text, double charWidth) {
    std::size_t points = 0;
    for (unsigned char c : text) points += (c & 0xC0) != 0x80;
    return static_cast<double>(points) * charWidth;
}

}  // namespace

std::string svgEscaped(const std::string& text) {
    std::string out;
    for (char c : text) {
        if (c == '&') out += "&amp;";
        else if (c == '<') out += "&lt;";
        else if (c == '>') out += "&gt;";
        else if (c == '"') out += "&quot;";
        else out += c;
    }
    return out;
}

SvgCaption svgCaption(const std::string& title, const std::vector<LegendEntry>& entries, double top, double width) {
    SvgCaption caption;
    double y = top + kLineHeight;
    caption.svg += "<text x=\"" + number(kPadding) + "\" y=\"" + number(y - 4) +
                   "\" font-family=\"sans-serif\" font-size=\"13\">" + svgEscaped(title) + "</text>\n";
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
            caption.svg += "<circle cx=\"" + number(x + kSwatch / 2) + "\" cy=\"" + number(swatchTop + kSwatch / 2) + "\" r=\"" +
                           number(kSwatch / 2 - 1) + "\" fill=\"" + entry.colour + "\" stroke=\"#000000\" stroke-width=\"1.5\"/>\n";
        else
            caption.svg += "<rect x=\"" + number(x) + "\" y=\"" + number(swatchTop) + "\" width=\"" + number(kSwatch) + "\" height=\"" +
                           number(kSwatch) + "\" fill=\"" + entry.colour + "\" stroke=\"#555555\" stroke-width=\"0.5\"/>\n";
        caption.svg += "<text x=\"" + number(x + kSwatch + 4) + "\" y=\"" + number(y - 4) +
                       "\" font-family=\"sans-serif\" font-size=\"" + number(kFontSize) + "\">" + svgEscaped(entry.label) + "</text>\n";
        x += needed;
    }
    caption.height = y - top + kPadding;
    return caption;
}

std::string svgLabel(const std::string& text, double x, double y, double width, const std::string& colour) {
    const double half = textWidth(text, 0.6 * 11.0) / 2.0 + 2.0;
    const double clamped = half * 2 >= width ? width / 2 : std::clamp(x, half, width - half);
    return "<text x=\"" + number(clamped) + "\" y=\"" + number(y) +
           "\" font-family=\"sans-serif\" font-size=\"11\" text-anchor=\"middle\" fill=\"" + colour +
           "\" stroke=\"#ffffff\" stroke-width=\"3\" paint-order=\"stroke\">" + svgEscaped(text) + "</text>\n";
}

}  // namespace libfloor::detail
