// SPDX-License-Identifier: GPL-3.0-or-later
#include "vertex_snapping.hpp"

#include "ring_simplicity.hpp"

#include <cmath>
#include <limits>

namespace libfloor::geojson {

namespace {

constexpr double kMinRingArea = 1e-4;  // m²: a ring with less (1 cm × 1 cm) is a line, not a room

double ringArea(const std::vector<Vec2>& ring) {
    double twice = 0.0;
    for (std::size_t i = 0; i < ring.size(); ++i) twice += cross(ring[i], ring[(i + 1) % ring.size()]);
    return std::abs(twice) / 2.0;
}

}  // namespace

std::array<long long, 2> VertexSnapper::cellOf(Vec2 p) const {
    return {static_cast<long long>(std::floor(p.x / m_tolerance)), static_cast<long long>(std::floor(p.y / m_tolerance))};
}

Vec2 VertexSnapper::snap(Vec2 p) {
    // A tolerance of zero, or a coordinate whose cell number would overflow, snaps nothing.
    if (!(m_tolerance > 0.0) || !isFinite(p) || std::abs(p.x / m_tolerance) > 1e15 || std::abs(p.y / m_tolerance) > 1e15) {
        return p;
    }
    const std::array<long long, 2> cell = cellOf(p);
    const Vec2* best = nullptr;
    double bestDistance = std::numeric_limits<double>::infinity();
    for (long long dx = -1; dx <= 1; ++dx) {
        for (long long dy = -1; dy <= 1; ++dy) {
            const auto it = m_cells.find({cell[0] + dx, cell[1] + dy});
            if (it == m_cells.end()) continue;
            for (const Vec2& q : it->second) {
                const double d = distance(p, q);
                if (d <= m_tolerance && d < bestDistance) {
                    best = &q;
                    bestDistance = d;
                }
            }
        }
    }
    if (best) return *best;
    m_cells[cell].push_back(p);
    return p;
}

std::vector<Vec2> snapRing(const std::vector<Vec2>& ring, VertexSnapper& snapper) {
    std::vector<Vec2> out;
    out.reserve(ring.size());
    for (const Vec2 p : ring) {
        const Vec2 q = snapper.snap(p);
        if (out.empty() || !(out.back() == q)) out.push_back(q);
    }
    while (out.size() > 1 && out.front() == out.back()) out.pop_back();
    return out;
}

std::optional<std::string> ringDefect(const std::vector<Vec2>& ring) {
    if (ring.size() < 3) return "it has " + std::to_string(ring.size()) + " distinct corner(s), fewer than 3";
    for (const Vec2 p : ring) {
        if (!isFinite(p)) return std::string("it has a coordinate that is not a finite number");
    }
    if (!isSimpleRing(ring)) return std::string("its edges cross or touch");
    if (ringArea(ring) < kMinRingArea) return std::string("it encloses less than 1 cm²");
    return std::nullopt;
}

}  // namespace libfloor::geojson
