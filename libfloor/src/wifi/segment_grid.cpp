// SPDX-License-Identifier: GPL-3.0-or-later
#include <libfloor/wifi/segment_grid.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace libfloor {
namespace {

// True when segment a→b touches the axis-aligned box [lo, hi] (separating axes: the box's two
// axes, done by the caller's cell range, and the segment's normal).
bool touchesBox(Vec2 a, Vec2 b, Vec2 lo, Vec2 hi) {
    if (std::max(a.x, b.x) < lo.x || std::min(a.x, b.x) > hi.x) return false;
    if (std::max(a.y, b.y) < lo.y || std::min(a.y, b.y) > hi.y) return false;
    const Vec2 d = b - a;
    const double s0 = cross(d, Vec2{lo.x, lo.y} - a);
    const double s1 = cross(d, Vec2{hi.x, lo.y} - a);
    const double s2 = cross(d, Vec2{hi.x, hi.y} - a);
    const double s3 = cross(d, Vec2{lo.x, hi.y} - a);
    const bool allPositive = s0 > 0 && s1 > 0 && s2 > 0 && s3 > 0;
    const bool allNegative = s0 < 0 && s1 < 0 && s2 < 0 && s3 < 0;
    return !allPositive && !allNegative;
}

}  // namespace

SegmentGrid::SegmentGrid(std::span<const GridSegment> segments, double cellSize) {
    if (segments.empty()) return;
    Vec2 lo{std::numeric_limits<double>::max(), std::numeric_limits<double>::max()};
    Vec2 hi{-lo.x, -lo.y};
    for (const GridSegment& s : segments) {
        lo = {std::min({lo.x, s.a.x, s.b.x}), std::min({lo.y, s.a.y, s.b.y})};
        hi = {std::max({hi.x, s.a.x, s.b.x}), std::max({hi.y, s.a.y, s.b.y})};
    }
    const double width = std::max(hi.x - lo.x, 1e-3);
    const double height = std::max(hi.y - lo.y, 1e-3);
    if (cellSize <= 0) {
        cellSize = std::sqrt(width * height / (4.0 * static_cast<double>(segments.size())));
        cellSize = std::clamp(cellSize, 0.5, 20.0);
    }
    constexpr double kMaxCellsPerAxis = 4096.0;
    cellSize = std::max(cellSize, std::max(width, height) / (kMaxCellsPerAxis - 3.0));
    // A margin of one cell on every side keeps segments on the border well inside the grid.
    m_cellSize = cellSize;
    m_origin = {lo.x - cellSize, lo.y - cellSize};
    m_columns = static_cast<int>(std::ceil(width / cellSize)) + 2;
    m_rows = static_cast<int>(std::ceil(height / cellSize)) + 2;

    const double margin = 1e-7 * m_cellSize;
    const std::size_t cellCount = static_cast<std::size_t>(m_columns) * static_cast<std::size_t>(m_rows);
    std::vector<std::vector<std::uint32_t>> lists(cellCount);
    auto cellOf = [&](double v, double origin, int count) {
        const int c = static_cast<int>(std::floor((v - origin) / m_cellSize));
        return std::clamp(c, 0, count - 1);
    };
    for (std::size_t id = 0; id < segments.size(); ++id) {
        const GridSegment& s = segments[id];
        const int c0 = cellOf(std::min(s.a.x, s.b.x) - margin, m_origin.x, m_columns);
        const int c1 = cellOf(std::max(s.a.x, s.b.x) + margin, m_origin.x, m_columns);
        const int r0 = cellOf(std::min(s.a.y, s.b.y) - margin, m_origin.y, m_rows);
        const int r1 = cellOf(std::max(s.a.y, s.b.y) + margin, m_origin.y, m_rows);
        for (int r = r0; r <= r1; ++r) {
            for (int c = c0; c <= c1; ++c) {
                const Vec2 cellLo{m_origin.x + c * m_cellSize - margin, m_origin.y + r * m_cellSize - margin};
                const Vec2 cellHi{m_origin.x + (c + 1) * m_cellSize + margin,
                                  m_origin.y + (r + 1) * m_cellSize + margin};
                if (touchesBox(s.a, s.b, cellLo, cellHi)) {
                    lists[static_cast<std::size_t>(r) * static_cast<std::size_t>(m_columns) +
                          static_cast<std::size_t>(c)]
                        .push_back(static_cast<std::uint32_t>(id));
                }
            }
        }
    }
    m_cellStart.assign(cellCount + 1, 0);
    for (std::size_t i = 0; i < cellCount; ++i) {
        m_cellStart[i + 1] = m_cellStart[i] + static_cast<std::uint32_t>(lists[i].size());
    }
    m_ids.reserve(m_cellStart.back());
    for (const auto& list : lists) m_ids.insert(m_ids.end(), list.begin(), list.end());
}

bool SegmentGrid::clip(Vec2& a, Vec2& b) const {
    // Liang–Barsky against the grid rectangle.
    const Vec2 lo = m_origin;
    const Vec2 hi{m_origin.x + m_columns * m_cellSize, m_origin.y + m_rows * m_cellSize};
    const Vec2 d = b - a;
    double t0 = 0.0;
    double t1 = 1.0;
    const double p[4] = {-d.x, d.x, -d.y, d.y};
    const double q[4] = {a.x - lo.x, hi.x - a.x, a.y - lo.y, hi.y - a.y};
    for (int i = 0; i < 4; ++i) {
        if (p[i] == 0.0) {
            if (q[i] < 0) return false;
            continue;
        }
        const double t = q[i] / p[i];
        if (p[i] < 0) t0 = std::max(t0, t);
        else t1 = std::min(t1, t);
        if (t0 > t1) return false;
    }
    const Vec2 start = a + d * t0;
    b = a + d * t1;
    a = start;
    return true;
}

}  // namespace libfloor
