// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/plots/error_cdf_plot.hpp>

#include <libfloor_rt/evaluation/track_evaluation.hpp>
#include <libfloor_rt/number_format.hpp>
#include <libfloor_rt/plots/svg_document.hpp>
#include <libfloor_rt/portable_math.hpp>

#include <algorithm>
#include <cmath>

namespace libfloor::rt {

namespace {

constexpr double kWidth = 760.0;
constexpr double kPlotHeight = 300.0;
constexpr double kLeft = 60.0, kRight = 20.0, kTop = 50.0;
constexpr double kLegendTop = 56.0, kLegendLine = 18.0;
constexpr const char* kColours[] = {"#2050d0", "#1a9a3a", "#d07020", "#a02090", "#606060"};

// Coordinates and figures to 0.01: the same bytes on every platform.
std::string number(double v) { return formatNumber(v, 2); }

// A step of 1, 2 or 5 times a power of ten giving at most about eight ticks.
double tickStep(double span) {
    const double raw = span / 8.0;
    const double power = portable::pow(10.0, std::floor(portable::log10(raw)));
    for (const double m : {1.0, 2.0, 5.0})
        if (m * power >= raw) return m * power;
    return 10.0 * power;
}

}  // namespace

std::string errorCdfSvg(std::span<const ErrorCdfSeries> series, const std::string& title) {
    double xMax = 1.0;
    for (const ErrorCdfSeries& s : series)
        if (!s.errorsM.empty()) xMax = std::max(xMax, std::ceil(quantile(s.errorsM, 0.95)));
    const double plotW = kWidth - kLeft - kRight, plotH = kPlotHeight;
    const double height = kTop + plotH + kLegendTop + kLegendLine * static_cast<double>(series.size());
    const auto px = [&](double e) { return kLeft + std::min(e, xMax) / xMax * plotW; };
    const auto py = [&](double share) { return kTop + (1.0 - share) * plotH; };

    SvgDocument svg({{"width", number(kWidth)}, {"height", number(height)}, {"font-family", "sans-serif"}, {"font-size", "12"}},
                    {.xmlDeclaration = false, .layout = SvgLayout::Flat});
    svg.element("rect", {{"width", "100%"}, {"height", "100%"}, {"fill", "white"}});
    svg.textElement("text", {{"x", number(kLeft)}, {"y", "24"}, {"font-size", "15"}}, title);
    svg.element("rect", {{"x", number(kLeft)}, {"y", number(kTop)}, {"width", number(plotW)}, {"height", number(plotH)}, {"fill", "none"},
                         {"stroke", "#888888"}});
    const double step = tickStep(xMax);
    for (double e = 0.0; e <= xMax + 1e-9; e += step) {
        svg.element("line", {{"x1", number(px(e))}, {"y1", number(kTop)}, {"x2", number(px(e))}, {"y2", number(kTop + plotH)},
                             {"stroke", "#eeeeee"}});
        svg.textElement("text", {{"x", number(px(e) - 8.0)}, {"y", number(kTop + plotH + 16.0)}, {"font-size", "10"}},
                        formatNumber(e, step >= 1.0 ? 0 : 1));
    }
    for (int k = 0; k <= 4; ++k) {
        const double share = k / 4.0;
        svg.element("line", {{"x1", number(kLeft)}, {"y1", number(py(share))}, {"x2", number(kLeft + plotW)}, {"y2", number(py(share))},
                             {"stroke", "#eeeeee"}});
        svg.textElement("text", {{"x", number(kLeft - 40.0)}, {"y", number(py(share) + 4.0)}, {"font-size", "10"}},
                        std::to_string(25 * k) + " %");
    }
    svg.textElement("text", {{"x", number(kLeft + plotW / 2.0 - 70.0)}, {"y", number(kTop + plotH + 34.0)}}, "horizontal error (m)");

    double legendY = kTop + plotH + kLegendTop;
    for (std::size_t i = 0; i < series.size(); ++i) {
        const ErrorCdfSeries& s = series[i];
        const char* colour = kColours[i % std::size(kColours)];
        std::vector<double> sorted = s.errorsM;
        std::sort(sorted.begin(), sorted.end());
        if (!sorted.empty()) {
            // A step function: the share rises by 1/n at each error.
            const double n = static_cast<double>(sorted.size());
            std::string points = number(px(0.0)) + "," + number(py(0.0)) + " ";
            for (std::size_t k = 0; k < sorted.size(); ++k) {
                points += number(px(sorted[k])) + "," + number(py(static_cast<double>(k) / n)) + " ";
                points += number(px(sorted[k])) + "," + number(py(static_cast<double>(k + 1) / n)) + " ";
            }
            points += number(px(xMax)) + "," + number(py(1.0));
            svg.element("polyline", {{"fill", "none"}, {"stroke", colour}, {"stroke-width", "2"}, {"points", points}});
        }
        svg.element("line", {{"x1", number(kLeft)}, {"y1", number(legendY - 4.0)}, {"x2", number(kLeft + 24.0)}, {"y2", number(legendY - 4.0)},
                             {"stroke", colour}, {"stroke-width", "3"}});
        const std::string figures = sorted.empty() ? "no points"
                                                   : std::to_string(sorted.size()) + " points, median " + number(quantile(sorted, 0.5)) +
                                                         " m, p75 " + number(quantile(sorted, 0.75)) + " m";
        svg.textElement("text", {{"x", number(kLeft + 32.0)}, {"y", number(legendY)}}, s.label + ": " + figures);
        legendY += kLegendLine;
    }
    return svg.finish();
}

}  // namespace libfloor::rt
