// SPDX-License-Identifier: GPL-3.0-or-later
#include "geometry/wall_solid.hpp"

#include "geometry/triangulation.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

namespace libfloor::detail {
namespace {

constexpr double kSliceEpsilon = 1e-9;  // m: cuts closer than this to each other or to the ends merge

using HeightRanges = std::vector<std::pair<double, double>>;  // solid z ranges, ascending

HeightRanges subtractRanges(const HeightRanges& from, const HeightRanges& minus) {
    HeightRanges result;
    for (auto [lo, hi] : from) {
        double cursor = lo;
        for (auto [mlo, mhi] : minus) {
            if (mhi <= cursor || mlo >= hi) {
                continue;
            }
            if (mlo > cursor) {
                result.emplace_back(cursor, mlo);
            }
            cursor = std::max(cursor, mhi);
        }
        if (hi > cursor) {
            result.emplace_back(cursor, hi);
        }
    }
    std::erase_if(result, [](const auto& range) { return range.second - range.first < kSliceEpsilon; });
    return result;
}

class WallSlicer {
public:
    WallSlicer(MeshBuilder& mesh, const WallSolidInput& input) : m_mesh(mesh), m_input(input) {
        m_across = perpendicularLeft(input.axisDirection);
        for (const Vec2& point : input.outline) {
            m_along.push_back(dot(point - input.axisOrigin, input.axisDirection));
        }
        const auto [lo, hi] = std::minmax_element(m_along.begin(), m_along.end());
        std::vector<double> cuts;
        for (const WallOpening& opening : input.openings) {
            for (double t : {opening.from, opening.to}) {
                if (t > *lo + kSliceEpsilon && t < *hi - kSliceEpsilon) {
                    cuts.push_back(t);
                }
            }
        }
        std::sort(cuts.begin(), cuts.end());
        m_bounds.push_back(*lo);
        for (double cut : cuts) {
            if (cut - m_bounds.back() > kSliceEpsilon) {
                m_bounds.push_back(cut);
            }
        }
        if (*hi - m_bounds.back() > kSliceEpsilon) {
            m_bounds.push_back(*hi);
        } else {
            m_bounds.back() = *hi;
        }
        for (std::size_t k = 0; k + 1 < m_bounds.size(); ++k) {
            m_profiles.push_back(profileAt(0.5 * (m_bounds[k] + m_bounds[k + 1])));
        }
    }

    void build() {
        buildSideFaces();
        buildRevealFaces();
        buildHorizontalFaces();
    }

private:
    std::size_t sliceCount() const { return m_profiles.size(); }

    HeightRanges profileAt(double t) const {
        const double base = m_input.baseZ;
        const double top = m_input.topZ;
        for (const WallOpening& opening : m_input.openings) {
            if (opening.from <= t && t <= opening.to) {
                const double openBottom = std::clamp(base + opening.bottom, base, top);
                const double openTop = std::clamp(base + opening.top, base, top);
                return subtractRanges({{base, top}}, {{openBottom, openTop}});
            }
        }
        return {{base, top}};
    }

    std::size_t sliceOf(double t) const {
        std::size_t k = 0;
        while (k + 1 < sliceCount() && t >= m_bounds[k + 1]) {
            ++k;
        }
        return k;
    }

    // The point of outline edge i at axis position t; exactly a vertex when t is the vertex's.
    Vec2 pointOnEdge(std::size_t i, double t) const {
        const std::size_t j = (i + 1) % m_input.outline.size();
        if (t == m_along[i]) {
            return m_input.outline[i];
        }
        if (t == m_along[j]) {
            return m_input.outline[j];
        }
        const double f = (t - m_along[i]) / (m_along[j] - m_along[i]);
        return m_input.outline[i] + (m_input.outline[j] - m_input.outline[i]) * f;
    }

    // Cut positions strictly inside edge i, in the edge's direction.
    std::vector<double> cutsInside(std::size_t i, const std::vector<double>& cuts) const {
        const std::size_t j = (i + 1) % m_input.outline.size();
        const double lo = std::min(m_along[i], m_along[j]);
        const double hi = std::max(m_along[i], m_along[j]);
        std::vector<double> inside;
        for (double cut : cuts) {
            if (cut > lo && cut < hi) {
                inside.push_back(cut);
            }
        }
        if (m_along[j] < m_along[i]) {
            std::reverse(inside.begin(), inside.end());
        }
        return inside;
    }

    // The footprint's cross-section at a cut: segments from low to high `across`.
    std::vector<std::pair<Vec2, Vec2>> crossSection(double cut) const {
        const std::size_t n = m_input.outline.size();
        std::vector<std::pair<double, Vec2>> crossings;
        for (std::size_t i = 0; i < n; ++i) {
            const std::size_t j = (i + 1) % n;
            if ((m_along[i] <= cut) != (m_along[j] <= cut)) {
                const Vec2 point = pointOnEdge(i, cut);
                crossings.emplace_back(dot(point - m_input.axisOrigin, m_across), point);
            }
        }
        std::stable_sort(crossings.begin(), crossings.end(),
                         [](const auto& a, const auto& b) { return a.first < b.first; });
        std::vector<std::pair<Vec2, Vec2>> segments;
        for (std::size_t k = 0; k + 1 < crossings.size(); k += 2) {
            segments.emplace_back(crossings[k].second, crossings[k + 1].second);
        }
        return segments;
    }

    void buildSideFaces() {
        const std::vector<double> cuts(m_bounds.begin() + 1, m_bounds.end() - 1);
        const std::size_t n = m_input.outline.size();
        for (std::size_t i = 0; i < n; ++i) {
            const std::size_t j = (i + 1) % n;
            std::vector<std::pair<double, Vec2>> points{{m_along[i], m_input.outline[i]}};
            for (double cut : cutsInside(i, cuts)) {
                points.emplace_back(cut, pointOnEdge(i, cut));
            }
            points.emplace_back(m_along[j], m_input.outline[j]);
            for (std::size_t k = 0; k + 1 < points.size(); ++k) {
                const auto& [tu, u] = points[k];
                const auto& [tv, v] = points[k + 1];
                if (u == v) {
                    continue;
                }
                double probe = 0.5 * (tu + tv);
                if (std::abs(tu - tv) < kSliceEpsilon) {
                    // An edge across the axis, possibly on a cut: the solid lies to its left.
                    probe += dot(perpendicularLeft(v - u), m_input.axisDirection) > 0.0 ? kSliceEpsilon : -kSliceEpsilon;
                }
                for (auto [lo, hi] : m_profiles[sliceOf(probe)]) {
                    m_mesh.verticalQuad(u, v, lo, hi);
                }
            }
        }
    }

    void buildRevealFaces() {
        for (std::size_t k = 1; k < sliceCount(); ++k) {
            const HeightRanges facingForward = subtractRanges(m_profiles[k - 1], m_profiles[k]);
            const HeightRanges facingBack = subtractRanges(m_profiles[k], m_profiles[k - 1]);
            if (facingForward.empty() && facingBack.empty()) {
                continue;
            }
            for (const auto& [low, high] : crossSection(m_bounds[k])) {
                for (auto [lo, hi] : facingForward) {
                    m_mesh.verticalQuad(low, high, lo, hi);
                }
                for (auto [lo, hi] : facingBack) {
                    m_mesh.verticalQuad(high, low, lo, hi);
                }
            }
        }
    }

    void buildHorizontalFaces() {
        // (height, faces up) → which slices have a solid range ending (up) or starting (down) there.
        std::map<std::pair<double, bool>, std::vector<bool>> levels;
        for (std::size_t k = 0; k < sliceCount(); ++k) {
            for (auto [lo, hi] : m_profiles[k]) {
                for (auto key : {std::pair{lo, false}, std::pair{hi, true}}) {
                    auto& slices = levels[key];
                    slices.resize(sliceCount(), false);
                    slices[k] = true;
                }
            }
        }
        for (const auto& [key, slices] : levels) {
            for (std::size_t first = 0; first < sliceCount();) {
                if (!slices[first]) {
                    ++first;
                    continue;
                }
                std::size_t last = first;
                while (last + 1 < sliceCount() && slices[last + 1]) {
                    ++last;
                }
                buildRegion(m_bounds[first], m_bounds[last + 1], key.first, key.second);
                first = last + 1;
            }
        }
    }

    // The footprint between two axis positions, triangulated, at height z.
    void buildRegion(double from, double to, double z, bool facesUp) {
        const std::size_t n = m_input.outline.size();
        std::vector<double> cuts;
        if (from > m_bounds.front()) {
            cuts.push_back(from);
        }
        if (to < m_bounds.back()) {
            cuts.push_back(to);
        }
        std::vector<Vec2> points;
        std::map<std::pair<double, double>, std::uint32_t> indexOf;
        auto indexFor = [&](Vec2 p) {
            auto [it, inserted] = indexOf.try_emplace({p.x, p.y}, static_cast<std::uint32_t>(points.size()));
            if (inserted) {
                points.push_back(p);
            }
            return it->second;
        };
        std::vector<std::uint32_t> boundary;
        for (std::size_t i = 0; i < n; ++i) {
            boundary.push_back(indexFor(m_input.outline[i]));
            for (double cut : cutsInside(i, cuts)) {
                boundary.push_back(indexFor(pointOnEdge(i, cut)));
            }
        }
        std::vector<std::array<std::uint32_t, 2>> constraints;
        for (std::size_t k = 0; k < boundary.size(); ++k) {
            constraints.push_back({boundary[k], boundary[(k + 1) % boundary.size()]});
        }
        const std::size_t boundaryCount = constraints.size();
        for (double cut : cuts) {
            for (const auto& [low, high] : crossSection(cut)) {
                constraints.push_back({indexFor(low), indexFor(high)});
            }
        }
        const PlanarTriangulation triangulation = triangulateConstrained(points, constraints, boundaryCount);
        // The cut segments split the footprint into components, each wholly on one side of a cut;
        // a component belongs to the run when its mean axis position does (area-weighted, so that
        // slivers along a cut cannot tip it).
        struct Weight {
            double area = 0.0, areaAlong = 0.0, along = 0.0;
            int corners = 0;
        };
        std::map<std::uint32_t, Weight> weights;
        auto alongOf = [&](Vec2 p) { return dot(p - m_input.axisOrigin, m_input.axisDirection); };
        for (std::size_t k = 0; k < triangulation.triangles.size(); ++k) {
            if (!triangulation.inside[k] || cuts.empty()) {
                continue;
            }
            const auto& triangle = triangulation.triangles[k];
            const Vec2 a = triangulation.points[triangle[0]];
            const Vec2 b = triangulation.points[triangle[1]];
            const Vec2 c = triangulation.points[triangle[2]];
            Weight& weight = weights[triangulation.component[k]];
            const double area = 0.5 * std::abs(cross(b - a, c - a));
            weight.area += area;
            weight.areaAlong += area * alongOf((a + b + c) * (1.0 / 3.0));
            weight.along += alongOf(a) + alongOf(b) + alongOf(c);
            weight.corners += 3;
        }
        for (std::size_t k = 0; k < triangulation.triangles.size(); ++k) {
            if (!triangulation.inside[k]) {
                continue;
            }
            if (!cuts.empty()) {
                const Weight& weight = weights[triangulation.component[k]];
                const double t = weight.area > 0.0 ? weight.areaAlong / weight.area : weight.along / weight.corners;
                if (t <= from || t >= to) {
                    continue;
                }
            }
            const auto& triangle = triangulation.triangles[k];
            const Vec2 a = triangulation.points[triangle[0]];
            const Vec2 b = triangulation.points[triangle[1]];
            const Vec2 c = triangulation.points[triangle[2]];
            if (facesUp) {
                m_mesh.triangle({a.x, a.y, z}, {b.x, b.y, z}, {c.x, c.y, z});
            } else {
                m_mesh.triangle({a.x, a.y, z}, {c.x, c.y, z}, {b.x, b.y, z});
            }
        }
    }

    MeshBuilder& m_mesh;
    const WallSolidInput& m_input;
    Vec2 m_across;
    std::vector<double> m_along;         // axis position of each outline point
    std::vector<double> m_bounds;        // slice boundaries, ascending: footprint start, cuts, footprint end
    std::vector<HeightRanges> m_profiles;  // per slice
};

}  // namespace

void appendWallSolid(MeshBuilder& mesh, const WallSolidInput& input) {
    if (input.outline.size() < 3 || !(input.topZ > input.baseZ)) {
        return;
    }
    WallSlicer(mesh, input).build();
}

}  // namespace libfloor::detail
