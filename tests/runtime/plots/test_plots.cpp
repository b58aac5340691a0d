// SPDX-License-Identifier: Apache-2.0
// The evaluation plots drawn through the runtime's SVG document: labels escaped, figures through
// the one number formatter, the same bytes on every call.
#include <libfloor_rt/plots/error_cdf_plot.hpp>
#include <libfloor_rt/plots/track_plot.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace libfloor::rt {
namespace {

std::size_t count(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
}

TEST(RuntimePlots, ErrorCdfEscapesLabelsAndWritesTheFiguresWithTwoDecimals) {
    const std::vector<ErrorCdfSeries> series{{"filter <live> & smoothed", {1.0, 2.0, 3.0, 4.0}}, {"wifi", {}}};
    const std::string svg = errorCdfSvg(series, "walk \"a\"");
    EXPECT_EQ(svg.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"760.00\"", 0), 0u) << svg.substr(0, 120);
    EXPECT_NE(svg.find(">walk &quot;a&quot;</text>"), std::string::npos);
    EXPECT_NE(svg.find(">filter &lt;live&gt; &amp; smoothed: 4 points, median 2.50 m, p75 3.25 m</text>"), std::string::npos);
    EXPECT_NE(svg.find(">wifi: no points</text>"), std::string::npos);
    EXPECT_EQ(count(svg, "<polyline"), 1u) << "an empty series draws no curve";
    EXPECT_EQ(svg.substr(svg.size() - 7), "</svg>\n");
    EXPECT_EQ(svg, errorCdfSvg(series, "walk \"a\""));
}

TEST(RuntimePlots, TrackPlotDrawsOnePanelPerFloorAndEscapesNames) {
    const std::vector<TrackPoint> track{{0, -0.001, 0.0, 0, false}, {1000, 5.0, 2.0, 0, true}, {2000, 5.0, 4.0, 1, false},
                                        {3000, 6.0, 4.0, 1, false}};
    TrackPlotInput input;
    input.floorNames = {"Ground & co", "First"};
    input.track = track;
    input.title = "walk <1>";
    const std::string svg = trackPlotSvg(input);
    EXPECT_NE(svg.find(">walk &lt;1&gt;</text>"), std::string::npos);
    EXPECT_NE(svg.find(">floor Ground &amp; co — green: truth"), std::string::npos);
    EXPECT_NE(svg.find(">floor First — green: truth"), std::string::npos);
    EXPECT_EQ(count(svg, "<polyline"), 2u) << "the estimate on each floor";
    EXPECT_EQ(count(svg, "stroke=\"#e07000\""), 1u) << "one point flagged lost";
    EXPECT_EQ(svg.find("-0.00"), std::string::npos);
    EXPECT_EQ(svg.find("nan"), std::string::npos);
    EXPECT_EQ(svg, trackPlotSvg(input));
}

}  // namespace
}  // namespace libfloor::rt
