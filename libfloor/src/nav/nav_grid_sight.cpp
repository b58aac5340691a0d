// SPDX-License-Identifier: GPL-3.0-or-later
#include "nav_grid_sight.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace libfloor::detail {
namespace {

double orient(Vec2 a, Vec2 b, Vec2 c) { return cross(b - a, c - a); }
int sign(double value) { return (value > 0.0) - (value < 0.0); }

// c on the closed segment a-b, given that the three are collinear.
bool withinBox(Vec2 c, Vec2 a, Vec2 b) {
    return c.x >= std::min(a.x, b.x) && c.x <= std::max(a.x, b.x) && c.y >= std::min(a.y, b.y) &&
           c.y <= std::max(a.y, b.y);
}

enum class Contact { None, Touch, Cross };

// How the walk p-q meets the boundary edge a-b: crossing it, or touching it at p or q only.
Contact contact(Vec2 p, Vec2 q, Vec2 a, Vec2 b) {
    const int o1 = sign(orient(a, b, p)), o2 = sign(orient(a, b, q));
    const int o3 = sign(orient(p, q, a)), o4 = sign(orient(p, q, b));
    if (o1 * o2 < 0 && o3 * o4 < 0) return Contact::Cross;
    // A boundary corner inside the walk (also covers collinear overlaps).
    if (o3 == 0 && a != p && a != q && withinBox(a, p, q)) return Contact::Cross;
    if (o4 == 0 && b != p && b != q && withinBox(b, p, q)) return Contact::Cross;
    const bool touchP = o1 == 0 && withinBox(p, a, b);
    const bool touchQ = o2 == 0 && withinBox(q, a, b);
    return touchP || touchQ ? Contact::Touch : Contact::None;
}

auto edgeKey(Vec2 a, Vec2 b) {
    if (std::tie(b.x, b.y) < std::tie(a.x, a.y)) std::swap(a, b);
    return std::make_tuple(a.x, a.y, b.x, b.y);
}

}  // namespace

LevelBoundaries::LevelBoundaries(const WalkableSurface& surface, const std::vector<std::vector<std::uint32_t>>& groups,
                                 double bucketSize)
    : m_surface(surface), m_bucketSize(bucketSize) {
    m_regionBounds.reserve(surface.regions.size());
    for (const SurfaceRegion& region : surface.regions) m_regionBounds.push_back(boundsOf(region.area));
    m_groups.resize(groups.size());
    using Key = decltype(edgeKey(Vec2{}, Vec2{}));
    std::vector<std::pair<Key, Edge>> all;
    for (std::size_t g = 0; g < groups.size(); ++g) {
        Group& group = m_groups[g];
        group.regions = groups[g];
        all.clear();
        for (std::uint32_t r : groups[g]) {
            auto addRing = [&](const std::vector<Vec2>& ring) {
                for (std::size_t k = 0; k < ring.size(); ++k) {
                    const Vec2 a = ring[k], b = ring[(k + 1) % ring.size()];
                    if (a != b) all.push_back({edgeKey(a, b), {a, b}});
                }
            };
            addRing(surface.regions[r].area.outer);
            for (const auto& hole : surface.regions[r].area.holes) addRing(hole);
            group.bounds.add(m_regionBounds[r].min);
            group.bounds.add(m_regionBounds[r].max);
        }
        // An edge two regions of the group share is inside the group, not on its boundary.
        std::stable_sort(all.begin(), all.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
        for (std::size_t k = 0; k < all.size();) {
            std::size_t next = k;
            while (next < all.size() && all[next].first == all[k].first) ++next;
            if ((next - k) % 2 == 1) group.edges.push_back(all[k].second);
            k = next;
        }
        if (group.bounds.empty()) continue;
        group.columns = static_cast<std::int32_t>(std::floor((group.bounds.max.x - group.bounds.min.x) / bucketSize)) + 1;
        group.rows = static_cast<std::int32_t>(std::floor((group.bounds.max.y - group.bounds.min.y) / bucketSize)) + 1;
        const auto cellCount = static_cast<std::size_t>(group.columns) * static_cast<std::size_t>(group.rows);
        std::vector<std::uint32_t> counts(cellCount + 1, 0);
        auto cellRange = [&](const Edge& e, auto&& visit) {
            const auto c0 = static_cast<std::int32_t>(std::floor((std::min(e.a.x, e.b.x) - group.bounds.min.x) / bucketSize));
            const auto c1 = static_cast<std::int32_t>(std::floor((std::max(e.a.x, e.b.x) - group.bounds.min.x) / bucketSize));
            const auto r0 = static_cast<std::int32_t>(std::floor((std::min(e.a.y, e.b.y) - group.bounds.min.y) / bucketSize));
            const auto r1 = static_cast<std::int32_t>(std::floor((std::max(e.a.y, e.b.y) - group.bounds.min.y) / bucketSize));
            for (std::int32_t r = std::max(r0, 0); r <= std::min(r1, group.rows - 1); ++r)
                for (std::int32_t c = std::max(c0, 0); c <= std::min(c1, group.columns - 1); ++c)
                    visit(static_cast<std::size_t>(r) * static_cast<std::size_t>(group.columns) + static_cast<std::size_t>(c));
        };
        for (const Edge& e : group.edges) cellRange(e, [&](std::size_t cell) { ++counts[cell + 1]; });
        for (std::size_t c = 0; c < cellCount; ++c) counts[c + 1] += counts[c];
        group.cellStart = counts;
        group.cellEdges.resize(counts.back());
        for (std::uint32_t e = 0; e < group.edges.size(); ++e)
            cellRange(group.edges[e], [&](std::size_t cell) { group.cellEdges[counts[cell]++] = e; });
    }
}

void LevelBoundaries::edgesNear(const Group& group, Vec2 p, Vec2 q, std::vector<Edge>& out) const {
    if (group.bounds.empty()) return;
    auto clampCell = [](double value, std::int32_t count) {
        return std::clamp(static_cast<std::int32_t>(std::floor(value)), 0, count - 1);
    };
    const std::int32_t c0 = clampCell((std::min(p.x, q.x) - group.bounds.min.x) / m_bucketSize, group.columns);
    const std::int32_t c1 = clampCell((std::max(p.x, q.x) - group.bounds.min.x) / m_bucketSize, group.columns);
    const std::int32_t r0 = clampCell((std::min(p.y, q.y) - group.bounds.min.y) / m_bucketSize, group.rows);
    const std::int32_t r1 = clampCell((std::max(p.y, q.y) - group.bounds.min.y) / m_bucketSize, group.rows);
    std::vector<std::uint32_t> ids;
    for (std::int32_t r = r0; r <= r1; ++r)
        for (std::int32_t c = c0; c <= c1; ++c) {
            const auto cell = static_cast<std::size_t>(r) * static_cast<std::size_t>(group.columns) + static_cast<std::size_t>(c);
            ids.insert(ids.end(), group.cellEdges.begin() + group.cellStart[cell],
                       group.cellEdges.begin() + group.cellStart[cell + 1]);
        }
    std::sort(ids.begin(), ids.end());
    ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
    for (std::uint32_t id : ids) out.push_back(group.edges[id]);
}

bool LevelBoundaries::insideAny(std::uint32_t group, Vec2 point) const {
    for (std::uint32_t r : m_groups[group].regions)
        if (m_regionBounds[r].contains(point) && containsHalfOpen(m_surface.regions[r].area, point)) return true;
    return false;
}

bool LevelBoundaries::segmentClear(std::uint32_t groupA, std::uint32_t groupB, Vec2 p, Vec2 q) const {
    std::vector<Edge> edges;
    edgesNear(m_groups[groupA], p, q, edges);
    if (groupB != groupA) {
        // Edges where the two groups meet (a stair's end on its floor) are inside the union.
        std::vector<Edge> other;
        edgesNear(m_groups[groupB], p, q, other);
        std::vector<bool> sharedA(edges.size(), false), sharedB(other.size(), false);
        for (std::size_t x = 0; x < edges.size(); ++x)
            for (std::size_t y = 0; y < other.size(); ++y)
                if (!sharedB[y] && edgeKey(edges[x].a, edges[x].b) == edgeKey(other[y].a, other[y].b)) {
                    sharedA[x] = sharedB[y] = true;
                    break;
                }
        std::vector<Edge> merged;
        for (std::size_t x = 0; x < edges.size(); ++x)
            if (!sharedA[x]) merged.push_back(edges[x]);
        for (std::size_t y = 0; y < other.size(); ++y)
            if (!sharedB[y]) merged.push_back(other[y]);
        edges = std::move(merged);
    }
    bool touched = false;
    for (const Edge& e : edges) {
        const Contact c = contact(p, q, e.a, e.b);
        if (c == Contact::Cross) return false;
        touched = touched || c == Contact::Touch;
    }
    if (!touched) return true;
    const Vec2 middle = (p + q) * 0.5;
    return insideAny(groupA, middle) || (groupB != groupA && insideAny(groupB, middle));
}

}  // namespace libfloor::detail
