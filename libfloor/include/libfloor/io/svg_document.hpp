// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The one way libfloor writes SVG: the floor plans, the Wi-Fi heatmaps, the accuracy maps and the
// navigation pictures. It is the runtime's writer (libfloor_rt/plots/svg_document.hpp, Apache-2.0,
// which GPL code may use; the runtime may not use libfloor), so that both draw the same way.
// Attribute values and text are escaped there; numbers go in already formatted
// (libfloor/io/number_format.hpp), so that each picture keeps its own precision.
//
//   SvgDocument svg({{"width", "40"}, {"height", "30"}}, {.layout = SvgLayout::Flat});
//   svg.element("rect", {{"width", "100%"}, {"height", "100%"}, {"fill", "#ffffff"}});
//   svg.textElement("text", {{"x", "4"}, {"y", "16"}}, "Floor F0 & F1");
//   const std::string text = svg.finish();

#include <libfloor_rt/plots/svg_document.hpp>

namespace libfloor {

using rt::escapeXml;
using rt::SvgAttributes;
using rt::SvgDocument;
using rt::SvgDocumentOptions;
using rt::SvgLayout;

}  // namespace libfloor
