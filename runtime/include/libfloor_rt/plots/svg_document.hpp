// SPDX-License-Identifier: Apache-2.0
#pragma once

// The one way the runtime and its tools write SVG: the walk plots, the error CDF and the route
// picture of floor-localize. Attribute values and text are escaped here; numbers go in already
// formatted (libfloor_rt/number_format.hpp), so that each plot keeps its own precision.
//
//   SvgDocument svg({{"width", "40"}, {"height", "30"}}, {.layout = SvgLayout::Flat});
//   svg.element("rect", {{"width", "100%"}, {"height", "100%"}, {"fill", "#ffffff"}});
//   svg.textElement("text", {{"x", "4"}, {"y", "16"}}, "Floor F0 & F1");
//   const std::string text = svg.finish();
//
// libfloor draws with this writer too (libfloor/io/svg_document.hpp).

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace libfloor::rt {

// Text and attribute content: & < > " escaped (attributes are always written in double quotes,
// so an apostrophe stays as it is), characters XML forbids (controls other than tab and newline,
// U+FFFE/U+FFFF) and invalid UTF-8 replaced by U+FFFD; valid UTF-8 is kept. Tab, newline and
// carriage return are written as character references (&#9; &#10; &#13;).
std::string escapeXml(std::string_view text);

// Name and value, in the order written. Values are plain text: escaped when written.
using SvgAttributes = std::vector<std::pair<std::string_view, std::string>>;

enum class SvgLayout {
    Indented,  // each element on its own line, two spaces per level of nesting
    Flat,      // each element on its own line, no indentation
};

struct SvgDocumentOptions {
    bool xmlDeclaration = true;  // start with <?xml version="1.0" encoding="UTF-8"?>
    SvgLayout layout = SvgLayout::Indented;
};

class SvgDocument {
public:
    // `root`: the attributes of the <svg> element after xmlns (width, height, viewBox, ...).
    explicit SvgDocument(SvgAttributes root, SvgDocumentOptions options = {});

    // For pictures whose size is known only once their content is drawn (a caption that wraps).
    void setRoot(SvgAttributes root);

    void beginGroup(const SvgAttributes& attributes);
    void endGroup();
    // A self-closing element: <name a="..."/>.
    void element(std::string_view name, const SvgAttributes& attributes);
    // An element holding text: <name a="...">content</name>.
    void textElement(std::string_view name, const SvgAttributes& attributes, std::string_view content);
    // Well-formed markup written by this project (pattern and mask definitions), not escaped.
    void markup(std::string_view text);

    // Closes every open group and the document; the result ends with a newline. A document
    // without content is one self-closing <svg .../>.
    std::string finish();

private:
    void indent();
    void writeAttributes(std::string& out, const SvgAttributes& attributes) const;

    SvgAttributes m_root;
    SvgDocumentOptions m_options;
    std::string m_body;
    int m_depth = 1;
};

}  // namespace libfloor::rt
