// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/plots/svg_document.hpp>

#include <gtest/gtest.h>

namespace libfloor::rt {
namespace {

TEST(SvgDocument, EscapesMarkupAndRepairsBrokenUtf8) {
    EXPECT_EQ(escapeXml("a<b>&\"c'"), "a&lt;b&gt;&amp;&quot;c'") << "attributes are double-quoted: an apostrophe stays";
    EXPECT_EQ(escapeXml("Caf\xC3\xA9 \xE2\x80\x94 \xF0\x9F\x9A\xAA"), "Caf\xC3\xA9 \xE2\x80\x94 \xF0\x9F\x9A\xAA");
    EXPECT_EQ(escapeXml("bad\xC3"), "bad\xEF\xBF\xBD");
    EXPECT_EQ(escapeXml("\xC0\xAF"), "\xEF\xBF\xBD\xEF\xBF\xBD") << "overlong forms are not UTF-8";
    EXPECT_EQ(escapeXml("\xED\xA0\x80"), "\xEF\xBF\xBD\xEF\xBF\xBD\xEF\xBF\xBD") << "nor are surrogates";
    EXPECT_EQ(escapeXml(std::string("a\x01z", 3)), "a\xEF\xBF\xBDz") << "XML 1.0 forbids most controls";
    EXPECT_EQ(escapeXml("line\nbreak\ttab"), "line&#10;break&#9;tab");
    EXPECT_EQ(escapeXml("&amp;"), "&amp;amp;") << "text is text, never markup";
}

TEST(SvgDocument, WritesNestedElementsIndentedAndClosesOpenGroups) {
    SvgDocument svg({{"width", "100"}, {"height", "50.5"}, {"viewBox", "0 0 100 50.5"}, {"font-family", "sans-serif"}});
    svg.beginGroup({{"class", "a&b"}});
    svg.element("rect", {{"width", "1"}});
    svg.textElement("text", {{"x", "2"}}, "<hi>");
    svg.beginGroup({{"id", "open"}});
    const std::string text = svg.finish();
    EXPECT_EQ(text,
              "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
              "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"100\" height=\"50.5\" viewBox=\"0 0 100 50.5\" "
              "font-family=\"sans-serif\">\n"
              "  <g class=\"a&amp;b\">\n"
              "    <rect width=\"1\"/>\n"
              "    <text x=\"2\">&lt;hi&gt;</text>\n"
              "    <g id=\"open\">\n"
              "    </g>\n"
              "  </g>\n"
              "</svg>\n");
}

TEST(SvgDocument, FlatLayoutWithoutDeclarationAndARootSetAtTheEnd) {
    SvgDocument svg({}, {.xmlDeclaration = false, .layout = SvgLayout::Flat});
    svg.element("rect", {{"width", "100%"}, {"fill", "white"}});
    svg.beginGroup({{"stroke", "none"}});
    svg.element("circle", {{"cx", "1"}, {"cy", "2"}, {"r", "3"}});
    svg.endGroup();
    svg.endGroup();  // nothing open: ignored
    svg.markup("<defs><marker id=\"m\"/></defs>");
    svg.textElement("text", {{"title", "\"Joe's\""}}, "floor 'L0' \xE2\x86\x95 L1");
    svg.setRoot({{"width", "10"}, {"height", "20"}});
    EXPECT_EQ(svg.finish(),
              "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"10\" height=\"20\">\n"
              "<rect width=\"100%\" fill=\"white\"/>\n"
              "<g stroke=\"none\">\n"
              "<circle cx=\"1\" cy=\"2\" r=\"3\"/>\n"
              "</g>\n"
              "<defs><marker id=\"m\"/></defs>\n"
              "<text title=\"&quot;Joe's&quot;\">floor 'L0' \xE2\x86\x95 L1</text>\n"
              "</svg>\n");
}

TEST(SvgDocument, AnEmptyDocumentIsOneSelfClosingElement) {
    EXPECT_EQ(SvgDocument({{"width", "1"}, {"height", "1"}}, {.xmlDeclaration = false, .layout = SvgLayout::Flat}).finish(),
              "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"1\" height=\"1\"/>\n");
    EXPECT_EQ(SvgDocument(SvgAttributes{}).finish(), "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\"/>\n");
}

TEST(SvgDocument, TheSameCallsGiveTheSameBytes) {
    auto draw = [] {
        SvgDocument svg(SvgAttributes{{"width", "3"}});
        for (int i = 0; i < 50; ++i) svg.element("line", {{"x1", std::to_string(i)}, {"label", "a<b"}});
        return svg.finish();
    };
    EXPECT_EQ(draw(), draw());
}

}  // namespace
}  // namespace libfloor::rt
