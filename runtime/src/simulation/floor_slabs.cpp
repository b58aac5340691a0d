// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/simulation/floor_slabs.hpp>

#include <algorithm>
#include <numeric>

namespace libfloor::rt {

namespace {

bool insideOutline(const SimOutline& outline, double x, double y) {
    bool inside = false;
    const auto& p = outline.points;
    for (std::size_t i = 0, j = p.size() - 1; i < p.size(); j = i++) {
        if ((p[i].second > y) == (p[j].second > y)) continue;
        const double xCross = p[i].first + (y - p[i].second) * (p[j].first - p[i].first) / (p[j].second - p[i].second);
        if (x < xCross) inside = !inside;
    }
    return inside;
}

}  // namespace

FloorSlabs::FloorSlabs(const SimulationScene& scene) {
    std::vector<std::size_t> order(scene.floors.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return scene.floors[a].elevation < scene.floors[b].elevation; });
    for (const std::size_t f : order) m_slabs.push_back({scene.floors[f].elevation, f});
    if (!order.empty()) {
        const SimFloor& top = scene.floors[order.back()];
        m_slabs.push_back({top.elevation + (top.height > 0.0 ? top.height : 3.0), order.back()});
    }
    for (const SimFloor& f : scene.floors) {
        std::vector<SimOutline> usable;
        for (const SimOutline& o : f.outlines) {
            if (o.points.size() >= 3) usable.push_back(o);
        }
        m_outlines.push_back(std::move(usable));
    }
}

bool FloorSlabs::covers(std::size_t floor, double x, double y) const {
    const std::vector<SimOutline>& outlines = m_outlines[floor];
    if (outlines.empty()) return true;
    bool added = false;
    for (const SimOutline& o : outlines) {
        if (!insideOutline(o, x, y)) continue;
        if (o.removed) return false;  // stairwells, shafts and atria have no slab
        added = true;
    }
    return added;
}

int FloorSlabs::crossed(double x0, double y0, double z0, double x1, double y1, double z1) const {
    int count = 0;
    for (const Slab& s : m_slabs) {
        if ((z0 < s.z) == (z1 < s.z)) continue;
        const double t = (s.z - z0) / (z1 - z0);
        if (covers(s.floor, x0 + t * (x1 - x0), y0 + t * (y1 - y0))) ++count;
    }
    return count;
}

}  // namespace libfloor::rt
