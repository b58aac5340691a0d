// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// A uniform 2D grid of segment ids: each cell lists the segments that touch it (cells grown by a
// tiny margin, so a segment through a cell corner is listed on every side). A query segment is
// walked cell by cell (Amanatides–Woo DDA), so a crossing test only sees nearby segments.

#include <libfloor/model/vec.hpp>

#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

namespace libfloor {

struct GridSegment {
    Vec2 a;
    Vec2 b;
};

class SegmentGrid {
public:
    SegmentGrid() = default;
    // cellSize <= 0 picks one from the segments' extent and count (about four cells per segment).
    SegmentGrid(std::span<const GridSegment> segments, double cellSize);

    // Calls visit(ids) for every cell the segment a→b passes through, in order along it. A
    // segment id may be reported by several cells.
    template <typename Visit>
    void visitCells(Vec2 a, Vec2 b, Visit&& visit) const;

    double cellSize() const { return m_cellSize; }
    int columns() const { return m_columns; }
    int rows() const { return m_rows; }
    bool empty() const { return m_ids.empty(); }

private:
    std::span<const std::uint32_t> cell(int column, int row) const {
        const auto index = static_cast<std::size_t>(row) * static_cast<std::size_t>(m_columns) +
                           static_cast<std::size_t>(column);
        return {m_ids.data() + m_cellStart[index], m_cellStart[index + 1] - m_cellStart[index]};
    }
    // Clips a→b to the grid's rectangle; false when it misses it.
    bool clip(Vec2& a, Vec2& b) const;

    Vec2 m_origin;
    double m_cellSize = 1.0;
    int m_columns = 0;
    int m_rows = 0;
    std::vector<std::uint32_t> m_cellStart;  // CSR offsets, columns*rows + 1 entries
    std::vector<std::uint32_t> m_ids;
};

template <typename Visit>
void SegmentGrid::visitCells(Vec2 a, Vec2 b, Visit&& visit) const {
    if (m_ids.empty() || !clip(a, b)) return;
    const double px = (a.x - m_origin.x) / m_cellSize;
    const double py = (a.y - m_origin.y) / m_cellSize;
    const double qx = (b.x - m_origin.x) / m_cellSize;
    const double qy = (b.y - m_origin.y) / m_cellSize;
    auto toCell = [](double v, int count) {
        const int c = static_cast<int>(std::floor(v));
        return c < 0 ? 0 : (c >= count ? count - 1 : c);
    };
    int column = toCell(px, m_columns);
    int row = toCell(py, m_rows);
    const int lastColumn = toCell(qx, m_columns);
    const int lastRow = toCell(qy, m_rows);
    const double dx = qx - px;
    const double dy = qy - py;
    const int stepX = dx > 0 ? 1 : (dx < 0 ? -1 : 0);
    const int stepY = dy > 0 ? 1 : (dy < 0 ? -1 : 0);
    constexpr double kInfinity = 1e300;
    const double deltaX = stepX != 0 ? 1.0 / std::abs(dx) : kInfinity;
    const double deltaY = stepY != 0 ? 1.0 / std::abs(dy) : kInfinity;
    double nextX = stepX > 0 ? (column + 1 - px) / dx : (stepX < 0 ? (px - column) / -dx : kInfinity);
    double nextY = stepY > 0 ? (row + 1 - py) / dy : (stepY < 0 ? (py - row) / -dy : kInfinity);
    // Rounding can make the walk miss the last cell by one step: the step bound stops it anyway.
    const int maxSteps = std::abs(lastColumn - column) + std::abs(lastRow - row) + 2;
    for (int step = 0; step <= maxSteps; ++step) {
        visit(cell(column, row));
        if (column == lastColumn && row == lastRow) break;
        if (nextX < nextY) {
            column += stepX;
            nextX += deltaX;
        } else {
            row += stepY;
            nextY += deltaY;
        }
        if (column < 0 || column >= m_columns || row < 0 || row >= m_rows) break;
    }
}

}  // namespace libfloor
