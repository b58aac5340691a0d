// SPDX-License-Identifier: GPL-3.0-or-later
#include "svg_document.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace libfloor {
namespace {

TEST(SvgDocument, NumbersHaveTwoDecimalsAtMostAndNoNegativeZero) {
    EXPECT_EQ(formatNumber(12.5), "12.5");
    EXPECT_EQ(formatNumber(3.0), "3");
    EXPECT_EQ(formatNumber(0.054), "0.05");
    EXPECT_EQ(formatNumber(-0.001), "0");
    EXPECT_EQ(formatNumber(-2.25), "-2.25");
    EXPECT_EQ(formatNumber(1234567.891), "1234567.89");
    EXPECT_EQ(formatNumber(std::nan("")), "0");
}

TEST(SvgDocument, EscapesMarkupAndRepairsBrokenUtf8) {
    EXPECT_EQ(escapeXml("a<b>&\"c'"), "a&lt;b&gt;&amp;&quot;c&apos;");
    EXPECT_EQ(escapeXml("Caf\xC3\xA9 \xE2\x80\x94 \xF0\x9F\x9A\xAA"), "Caf\xC3\xA9 \xE2\x80\x94 \xF0\x9F\x9A\xAA");
    EXPECT_EQ(escapeXml("bad\xC3"), "bad\xEF\xBF\xBD");
    EXPECT_EQ(escapeXml("\xC0\xAF"), "\xEF\xBF\xBD\xEF\xBF\xBD") << "overlong forms are not UTF-8";
    EXPECT_EQ(escapeXml("\xED\xA0\x80"), "\xEF\xBF\xBD\xEF\xBF\xBD\xEF\xBF\xBD") << "nor are surrogates";
    EXPECT_EQ(escapeXml(std::string("a\x01z", 3)), "a\xEF\xBF\xBDz") << "XML 1.0 forbids most controls";
    EXPECT_EQ(escapeXml("line\nbreak"), "line&#10;break");
}

TEST(SvgDocument, WritesNestedElementsAndClosesOpenGroups) {
    SvgDocument svg(100, 50.5);
    svg.beginGroup({{"class", "a&b"}});
    svg.element("rect", {{"width", "1"}});
    svg.textElement("text", {{"x", "2"}}, "<hi>");
    const std::string text = svg.finish();
    EXPECT_EQ(text,
              "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
              "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"100\" height=\"50.5\" viewBox=\"0 0 100 50.5\" "
              "font-family=\"sans-serif\">\n"
              "  <g class=\"a&amp;b\">\n"
              "    <rect width=\"1\"/>\n"
              "    <text x=\"2\">&lt;hi&gt;</text>\n"
              "  </g>\n"
              "</svg>\n");
}

}  // namespace
}  // namespace libfloor
