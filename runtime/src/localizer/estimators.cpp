// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/localizer/estimators.hpp>

#include <libfloor_rt/portable_math.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace libfloor::rt {

namespace {

struct Moments {
    double w = 0.0, x = 0.0, y = 0.0, z = 0.0, xx = 0.0, yy = 0.0, s = 0.0, c = 0.0;
    void add(const Particle& p) noexcept {
        w += p.weight;
        x += p.weight * p.x;
        y += p.weight * p.y;
        z += p.weight * p.z;
        xx += p.weight * p.x * p.x;
        yy += p.weight * p.y * p.y;
        s += p.weight * portable::sin(p.heading);
        c += p.weight * portable::cos(p.heading);
    }
};

// The spread and the per-floor weights of the whole set (shifted by the mean for precision).
void describeSet(std::span<const Particle> particles, std::size_t floorCount, PositionEstimate& e, int floor) {
    double total = 0.0, mx = 0.0, my = 0.0;
    for (const Particle& p : particles) {
        total += p.weight;
        mx += p.weight * p.x;
        my += p.weight * p.y;
    }
    if (!(total > 0.0)) return;
    mx /= total;
    my /= total;
    double var = 0.0, onFloor = 0.0;
    for (const Particle& p : particles) {
        var += p.weight * ((p.x - mx) * (p.x - mx) + (p.y - my) * (p.y - my));
        if (p.floor == floor) onFloor += p.weight;
    }
    (void)floorCount;
    e.sigmaM = std::sqrt(std::max(0.0, var / total));
    e.floorProbability = onFloor / total;
}

}  // namespace

PositionEstimate weightedMean(std::span<const Particle> particles, std::size_t floorCount) {
    PositionEstimate e;
    Moments m;
    std::vector<double> perFloor(std::max<std::size_t>(1, floorCount), 0.0);
    for (const Particle& p : particles) {
        m.add(p);
        if (p.floor < perFloor.size()) perFloor[p.floor] += p.weight;
    }
    if (!(m.w > 0.0)) return e;
    e.valid = true;
    e.x = m.x / m.w;
    e.y = m.y / m.w;
    e.z = m.z / m.w;
    e.heading = portable::atan2(m.s, m.c);
    e.floor = static_cast<int>(std::max_element(perFloor.begin(), perFloor.end()) - perFloor.begin());
    describeSet(particles, floorCount, e, e.floor);
    return e;
}

ClusterEstimator::ClusterEstimator(const LocalizerMap& map, double cellM, double radiusM)
    : m_floorCount(std::max<std::size_t>(1, map.floorElevations.size())), m_cell(cellM > 0.0 ? cellM : 1.0),
      m_radius(radiusM) {
    double minX = std::numeric_limits<double>::max(), minY = minX, maxX = -minX, maxY = -minX;
    for (const NavVertex& v : map.mesh.vertices) {
        minX = std::min<double>(minX, v.x);
        minY = std::min<double>(minY, v.y);
        maxX = std::max<double>(maxX, v.x);
        maxY = std::max<double>(maxY, v.y);
    }
    if (map.hasGrid) {
        for (std::uint32_t v = 0; v < map.grid.vertices.size(); ++v) {
            const NavPoint p = map.grid.position(v);
            minX = std::min(minX, p.x);
            minY = std::min(minY, p.y);
            maxX = std::max(maxX, p.x);
            maxY = std::max(maxY, p.y);
        }
    }
    if (!(maxX >= minX)) minX = minY = maxX = maxY = 0.0;
    // One cell of margin on each side, and a cap so that a bad extent cannot take all memory.
    m_minX = minX - m_cell;
    m_minY = minY - m_cell;
    m_columns = std::clamp<std::int64_t>(static_cast<std::int64_t>((maxX - minX) / m_cell) + 3, 1, 4096);
    m_rows = std::clamp<std::int64_t>(static_cast<std::int64_t>((maxY - minY) / m_cell) + 3, 1, 4096);
    m_floorCount = std::min<std::size_t>(m_floorCount, 1u << 20);
    m_weight.assign(m_floorCount * static_cast<std::size_t>(m_columns * m_rows), 0.0);
}

std::int64_t ClusterEstimator::cellOf(const Particle& p) const noexcept {
    const std::int64_t i = std::clamp<std::int64_t>(static_cast<std::int64_t>(std::floor((p.x - m_minX) / m_cell)), 0, m_columns - 1);
    const std::int64_t j = std::clamp<std::int64_t>(static_cast<std::int64_t>(std::floor((p.y - m_minY) / m_cell)), 0, m_rows - 1);
    const std::int64_t f = std::min<std::int64_t>(p.floor, static_cast<std::int64_t>(m_floorCount) - 1);
    return (f * m_rows + j) * m_columns + i;
}

PositionEstimate ClusterEstimator::estimate(std::span<const Particle> particles, const NavMeshLocator* locator) {
    m_touched.clear();
    for (const Particle& p : particles) {
        if (!(p.weight > 0.0)) continue;
        const std::int64_t c = cellOf(p);
        if (m_weight[static_cast<std::size_t>(c)] == 0.0) m_touched.push_back(c);
        m_weight[static_cast<std::size_t>(c)] += p.weight;
    }
    PositionEstimate e;
    if (m_touched.empty()) return e;
    // Ascending cell order, so that ties go to the same cell whatever the particle order.
    std::sort(m_touched.begin(), m_touched.end());
    double bestScore = -1.0;
    std::int64_t best = m_touched.front();
    for (const std::int64_t c : m_touched) {
        const std::int64_t i = c % m_columns, j = (c / m_columns) % m_rows;
        double score = 0.0;
        for (std::int64_t dj = -1; dj <= 1; ++dj) {
            for (std::int64_t di = -1; di <= 1; ++di) {
                if (i + di < 0 || i + di >= m_columns || j + dj < 0 || j + dj >= m_rows) continue;
                score += m_weight[static_cast<std::size_t>(c + dj * m_columns + di)];
            }
        }
        if (score > bestScore) {
            bestScore = score;
            best = c;
        }
    }
    for (const std::int64_t c : m_touched) m_weight[static_cast<std::size_t>(c)] = 0.0;

    const int floor = static_cast<int>(best / (m_columns * m_rows));
    const double cx = m_minX + (static_cast<double>(best % m_columns) + 0.5) * m_cell;
    const double cy = m_minY + (static_cast<double>((best / m_columns) % m_rows) + 0.5) * m_cell;
    Moments m;
    const double r2 = m_radius * m_radius;
    for (const Particle& p : particles) {
        if (p.floor != floor) continue;
        if ((p.x - cx) * (p.x - cx) + (p.y - cy) * (p.y - cy) <= r2) m.add(p);
    }
    if (!(m.w > 0.0)) return e;
    e.valid = true;
    e.x = m.x / m.w;
    e.y = m.y / m.w;
    e.z = m.z / m.w;
    e.heading = portable::atan2(m.s, m.c);
    e.floor = floor;
    if (locator && !locator->locate({e.x, e.y, e.z}, 1.5)) {
        // Off the walkable mesh (a wall between two groups, a hole): the nearest particle is on it.
        double nearest = std::numeric_limits<double>::max();
        const double mx = e.x, my = e.y;
        for (const Particle& p : particles) {
            if (p.floor != floor || !(p.weight > 0.0)) continue;
            const double d = (p.x - mx) * (p.x - mx) + (p.y - my) * (p.y - my);
            if (d < nearest && d <= r2) {
                nearest = d;
                e.x = p.x;
                e.y = p.y;
                e.z = p.z;
            }
        }
    }
    describeSet(particles, m_floorCount, e, floor);
    return e;
}

}  // namespace libfloor::rt
