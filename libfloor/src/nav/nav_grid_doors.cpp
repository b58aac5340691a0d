// SPDX-License-Identifier: GPL-3.0-or-later
// Door estimation for plans without door labels (thesis L5419–L5423, [Ebn+16]): the blocked grid
// points around a vertex in a door form a thin line (the wall on both sides of the opening), so
// their 2D covariance is strongly elongated and centred on the vertex. A corridor's middle can
// look alike, so the opening must also widen on both sides (a wall with rooms behind it, not a
// long passage).

#include "nav_grid_stages.hpp"

#include <cmath>
#include <cstdint>
#include <vector>

namespace libfloor::detail {
namespace {

class FloorOccupancy {
public:
    FloorOccupancy(const NavGrid& grid, std::uint8_t floor)
        : m_columns(grid.header.columnCount), m_rows(grid.header.rowCount), m_spacingCm(grid.header.spacingCm),
          m_free(static_cast<std::size_t>(m_columns) * m_rows, 0) {
        for (const rt::NavGridVertex& v : grid.vertices) {
            if (v.floorIndex != floor || (v.flags & rt::kNavShaft) != 0) continue;
            const auto c = static_cast<rt::NavSurfaceClass>(v.surfaceClass);
            if (c == rt::NavSurfaceClass::Floor || c == rt::NavSurfaceClass::Door || c == rt::NavSurfaceClass::Outdoor ||
                c == rt::NavSurfaceClass::Elevator)
                m_free[index(v.xCm / m_spacingCm, v.yCm / m_spacingCm)] = 1;
        }
    }

    // Outside the grid's rectangle counts as blocked.
    bool isFree(std::int64_t i, std::int64_t j) const {
        if (i < 0 || j < 0 || i >= m_columns || j >= m_rows) return false;
        return m_free[index(i, j)] != 0;
    }

    // How far one can go from cell (i, j) along ±direction before a blocked cell (the smaller side).
    double halfWidth(double i, double j, double dx, double dy, double limitCells) const {
        double result = limitCells;
        for (double side : {-1.0, 1.0}) {
            double step = 0.0;
            while (step < limitCells &&
                   isFree(std::llround(i + side * step * dx), std::llround(j + side * step * dy)))
                step += 0.5;
            result = std::min(result, step);
        }
        return result;
    }

private:
    std::size_t index(std::int64_t i, std::int64_t j) const {
        return static_cast<std::size_t>(j) * m_columns + static_cast<std::size_t>(i);
    }
    std::uint32_t m_columns;
    std::uint32_t m_rows;
    std::uint16_t m_spacingCm;
    std::vector<std::uint8_t> m_free;
};

}  // namespace

void estimateDoors(NavGrid& grid, const std::vector<bool>& estimateOnFloor, const NavGridOptions& options) {
    if (grid.vertices.empty()) return;
    const double gs = grid.header.spacingCm / 100.0;
    const double radiusCells = options.doorRadius / gs;
    const auto reach = static_cast<std::int32_t>(std::floor(radiusCells));
    std::vector<std::pair<std::int32_t, std::int32_t>> window;
    for (std::int32_t dj = -reach; dj <= reach; ++dj)
        for (std::int32_t di = -reach; di <= reach; ++di)
            if ((di != 0 || dj != 0) && di * di + dj * dj <= radiusCells * radiusCells) window.emplace_back(di, dj);

    for (std::size_t f = 0; f < estimateOnFloor.size(); ++f) {
        if (!estimateOnFloor[f]) continue;
        const FloorOccupancy occupancy(grid, static_cast<std::uint8_t>(f));
        for (rt::NavGridVertex& v : grid.vertices) {
            const auto c = static_cast<rt::NavSurfaceClass>(v.surfaceClass);
            if (v.floorIndex != f || (v.flags & (rt::kNavShaft | rt::kNavDoor)) != 0 ||
                (c != rt::NavSurfaceClass::Floor && c != rt::NavSurfaceClass::Outdoor))
                continue;
            const std::int64_t i = v.xCm / grid.header.spacingCm, j = v.yCm / grid.header.spacingCm;
            double n = 0, sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;  // in cells
            for (const auto& [di, dj] : window) {
                if (occupancy.isFree(i + di, j + dj)) continue;
                n += 1;
                sx += di;
                sy += dj;
                sxx += di * di;
                syy += dj * dj;
                sxy += di * dj;
            }
            if (n < 4) continue;
            const double mx = sx / n, my = sy / n;
            if (std::hypot(mx, my) > radiusCells / 3.0) continue;  // obstacles on one side only
            const double a = sxx / n - mx * mx, b = sxy / n - mx * my, d = syy / n - my * my;
            const double mean = (a + d) / 2.0, spread = std::sqrt((a - d) * (a - d) / 4.0 + b * b);
            const double major = mean + spread, minor = std::max(mean - spread, 0.0);
            if (major <= 0.0 || major < options.doorEigenRatio * minor) continue;
            // Major axis: along the wall; minor axis: the way through the opening.
            double ax = b, ay = major - a;
            if (std::hypot(ax, ay) < 1e-12) {
                ax = a >= d ? 1.0 : 0.0;
                ay = a >= d ? 0.0 : 1.0;
            }
            const double norm = std::hypot(ax, ay);
            ax /= norm;
            ay /= norm;
            const double throughX = -ay, throughY = ax;
            const double limit = 2.0 * radiusCells;
            const double here = occupancy.halfWidth(static_cast<double>(i), static_cast<double>(j), ax, ay, limit);
            bool widens = true;
            for (double side : {-1.0, 1.0}) {
                const double ci = static_cast<double>(i) + side * radiusCells * throughX;
                const double cj = static_cast<double>(j) + side * radiusCells * throughY;
                widens = widens && occupancy.halfWidth(ci, cj, ax, ay, limit) >= here + 1.0;
            }
            if (widens) v.flags |= rt::kNavDoor | rt::kNavDoorEstimated;
        }
    }
}

}  // namespace libfloor::detail
