// SPDX-License-Identifier: GPL-3.0-or-later
// Wall-distance importance (3.30), computed once after the grid is built (thesis L6057). The
// blocked positions are the grid points an exterior vertex has no planar neighbour at; the
// nearest one is found by propagating source points along the edges (each vertex hands its
// nearest source on and keeps a neighbour's when that one is closer), in the order of a
// Dijkstra run, so the result is the exact nearest source in all but contrived layouts.

#include "nav_grid_stages.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <vector>

namespace libfloor::detail {

void computeImportance(NavGrid& grid, const NavGridOptions& options) {
    const rt::NavGridView view = grid.view();
    const std::size_t n = grid.vertices.size();
    if (n == 0) return;
    const double gs = view.spacing();
    std::vector<rt::NavPoint> position(n);
    for (std::uint32_t v = 0; v < n; ++v) position[v] = view.position(v);
    auto distanceTo = [&](std::uint32_t v, const rt::NavPoint& s) {
        const rt::NavPoint& p = position[v];
        return std::sqrt((p.x - s.x) * (p.x - s.x) + (p.y - s.y) * (p.y - s.y) + (p.z - s.z) * (p.z - s.z));
    };

    std::vector<double> best(n, std::numeric_limits<double>::infinity());
    std::vector<rt::NavPoint> source(n);
    using Entry = std::pair<double, std::uint32_t>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
    for (std::uint32_t v = 0; v < n; ++v) {
        bool present[3][3] = {};
        present[1][1] = true;
        const rt::NavPoint& p = position[v];
        for (std::uint32_t u : view.neighboursOf(v)) {
            const rt::NavPoint& q = position[u];
            const int dx = (q.x > p.x + gs / 2) - (q.x < p.x - gs / 2);
            const int dy = (q.y > p.y + gs / 2) - (q.y < p.y - gs / 2);
            present[dy + 1][dx + 1] = true;
        }
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
                if (present[dy + 1][dx + 1]) continue;
                const rt::NavPoint s{p.x + dx * gs, p.y + dy * gs, p.z};
                const double d = distanceTo(v, s);
                if (d < best[v]) {
                    best[v] = d;
                    source[v] = s;
                }
            }
        if (std::isfinite(best[v])) queue.emplace(best[v], v);
    }
    while (!queue.empty()) {
        const auto [d, v] = queue.top();
        queue.pop();
        if (d > best[v]) continue;
        for (std::uint32_t u : view.neighboursOf(v)) {
            const double candidate = distanceTo(u, source[v]);
            if (candidate < best[u]) {
                best[u] = candidate;
                source[u] = source[v];
                queue.emplace(candidate, u);
            }
        }
    }
    const double sigma = options.importanceSigma;
    const double floorValue = std::ceil(options.importanceFloor * 65535.0);
    for (std::uint32_t v = 0; v < n; ++v) {
        const double iota = std::isfinite(best[v]) ? 1.0 - std::exp(-best[v] * best[v] / (2.0 * sigma * sigma)) : 1.0;
        const double quantised = std::clamp(std::round(iota * 65535.0), floorValue, 65535.0);
        grid.vertices[v].importance = static_cast<std::uint16_t>(quantised);
    }
}

}  // namespace libfloor::detail
