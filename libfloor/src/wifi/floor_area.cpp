// SPDX-License-Identifier: GPL-3.0-or-later
#include <libfloor/wifi/floor_area.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace libfloor {
namespace {

double distanceToSegment(Vec2 p, Vec2 a, Vec2 b) {
    const Vec2 d = b - a;
    const double len2 = dot(d, d);
    const double t = len2 > 0 ? std::clamp(dot(p - a, d) / len2, 0.0, 1.0) : 0.0;
    return distance(p, a + d * t);
}

}  // namespace

FloorArea::FloorArea(const std::vector<FloorPolygon>& polygons) {
    double minY = std::numeric_limits<double>::max();
    double maxY = -minY;
    for (std::size_t p = 0; p < polygons.size(); ++p) {
        const auto& points = polygons[p].points;
        if (points.size() < 3) continue;
        for (std::size_t i = 0; i < points.size(); ++i) {
            const Vec2 a = points[i];
            const Vec2 b = points[(i + 1) % points.size()];
            m_edges.push_back({a, b, static_cast<std::uint32_t>(p), polygons[p].role == PolygonRole::Remove});
            minY = std::min({minY, a.y, b.y});
            maxY = std::max({maxY, a.y, b.y});
        }
    }
    if (m_edges.empty()) return;
    const std::size_t bands = std::clamp<std::size_t>(m_edges.size() / 2, 1, 4096);
    m_minY = minY;
    m_bandHeight = std::max((maxY - minY) / static_cast<double>(bands), 1e-9);
    auto bandOf = [&](double y) {
        const auto b = static_cast<long>(std::floor((y - m_minY) / m_bandHeight));
        return static_cast<std::size_t>(std::clamp<long>(b, 0, static_cast<long>(bands) - 1));
    };
    std::vector<std::vector<std::uint32_t>> lists(bands);
    for (std::size_t e = 0; e < m_edges.size(); ++e) {
        const Edge& edge = m_edges[e];
        const std::size_t b0 = bandOf(std::min(edge.a.y, edge.b.y));
        const std::size_t b1 = bandOf(std::max(edge.a.y, edge.b.y));
        for (std::size_t b = b0; b <= b1; ++b) lists[b].push_back(static_cast<std::uint32_t>(e));
    }
    m_bandStart.assign(bands + 1, 0);
    for (std::size_t b = 0; b < bands; ++b) {
        m_bandStart[b + 1] = m_bandStart[b] + static_cast<std::uint32_t>(lists[b].size());
    }
    for (const auto& list : lists) m_bandEdges.insert(m_bandEdges.end(), list.begin(), list.end());
}

bool FloorArea::contains(Vec2 point) const {
    if (m_edges.empty()) return false;
    const double band = std::floor((point.y - m_minY) / m_bandHeight);
    const auto bands = static_cast<double>(m_bandStart.size() - 1);
    if (!(band >= 0 && band < bands)) {
        // Points just on the top edge of the extent fall in the last band; others are outside.
        if (band != bands) return false;
    }
    const auto b = static_cast<std::size_t>(std::min(band, bands - 1));
    bool inAdd = false;
    bool inRemove = false;
    bool parity = false;
    std::uint32_t current = std::numeric_limits<std::uint32_t>::max();
    bool currentRemove = false;
    auto finish = [&] {
        if (current == std::numeric_limits<std::uint32_t>::max() || !parity) return;
        (currentRemove ? inRemove : inAdd) = true;
    };
    for (std::uint32_t i = m_bandStart[b]; i < m_bandStart[b + 1]; ++i) {
        const Edge& e = m_edges[m_bandEdges[i]];
        if (e.polygon != current) {
            finish();
            current = e.polygon;
            currentRemove = e.remove;
            parity = false;
        }
        if ((e.a.y > point.y) != (e.b.y > point.y)) {
            const double x = e.a.x + (point.y - e.a.y) * (e.b.x - e.a.x) / (e.b.y - e.a.y);
            if (point.x < x) parity = !parity;
        }
    }
    finish();
    return inAdd && !inRemove;
}

double FloorArea::distanceOutside(Vec2 point) const {
    if (contains(point)) return 0.0;
    double best = std::numeric_limits<double>::max();
    for (const Edge& e : m_edges) {
        if (!e.remove) best = std::min(best, distanceToSegment(point, e.a, e.b));
    }
    // Inside an add polygon but in a hole: the distance to the hole's rim.
    for (const Edge& e : m_edges) {
        if (e.remove) best = std::min(best, distanceToSegment(point, e.a, e.b));
    }
    return best == std::numeric_limits<double>::max() ? 0.0 : best;
}

}  // namespace libfloor
