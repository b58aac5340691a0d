// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Shared by the planning tests: rank correlation and synthetic buildings whose placement answer
// is known.

#include <libfloor/model/building.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numeric>
#include <string>
#include <vector>

namespace libfloor::test {

// A rectangle of drywall, one floor 3 m high, with the access points given (x, y at 2.5 m).
inline Building wallsAround(const std::string& id, double width, double depth, const std::vector<Vec2>& accessPoints) {
    Building b;
    b.id = id;
    Floor f;
    f.id = "f0";
    f.polygons.push_back({"outline", "", PolygonRole::Add, false, {{0, 0}, {width, 0}, {width, depth}, {0, depth}}});
    const Vec2 corners[4] = {{0, 0}, {width, 0}, {width, depth}, {0, depth}};
    for (int i = 0; i < 4; ++i) {
        Wall w;
        w.id = "wall-" + std::to_string(i + 1);
        w.start = corners[i];
        w.end = corners[(i + 1) % 4];
        w.thickness = 0.1;
        w.material = WallMaterial::Drywall;
        f.walls.push_back(w);
    }
    b.floors.push_back(f);
    for (std::size_t i = 0; i < accessPoints.size(); ++i) {
        AccessPoint ap;
        ap.id = "ap-" + std::to_string(i + 1);
        ap.bssids = {"02:00:00:00:00:0" + std::to_string(i + 1)};
        ap.floor = "f0";
        ap.position = Vec3{accessPoints[i].x, accessPoints[i].y, 2.5};
        b.accessPoints.push_back(ap);
    }
    return b;
}

// 60 m × 3 m, two access points at its west end (x = 2): the east end hears none of them above
// −90 dBm (empiric model: −40 dBm − 30 log10(58) = −92.9 dBm).
inline constexpr double kCorridorLengthM = 60.0;
inline Building corridorBuilding() { return wallsAround("corridor", kCorridorLengthM, 3.0, {{2.0, 0.5}, {2.0, 2.5}}); }

// 40 m × 10 m, two access points on the mirror axis x = 20: every place reads as its mirror image.
inline constexpr double kSymmetricWidthM = 40.0;
inline constexpr double kSymmetricDepthM = 10.0;
inline Building symmetricBuilding() {
    return wallsAround("symmetric", kSymmetricWidthM, kSymmetricDepthM, {{20.0, 1.0}, {20.0, 9.0}});
}

// Ranks from 1, ties get the mean of their ranks.
inline std::vector<double> ranksOf(const std::vector<double>& values) {
    std::vector<std::size_t> order(values.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return values[a] < values[b]; });
    std::vector<double> ranks(values.size());
    for (std::size_t i = 0; i < order.size();) {
        std::size_t j = i;
        while (j + 1 < order.size() && values[order[j + 1]] == values[order[i]]) ++j;
        const double rank = 0.5 * static_cast<double>(i + j) + 1.0;
        for (std::size_t k = i; k <= j; ++k) ranks[order[k]] = rank;
        i = j + 1;
    }
    return ranks;
}

// Spearman's ρ: the Pearson correlation of the ranks; 0 when either side is constant.
inline double spearman(const std::vector<double>& a, const std::vector<double>& b) {
    const std::vector<double> ra = ranksOf(a), rb = ranksOf(b);
    const auto n = static_cast<double>(ra.size());
    if (ra.size() < 2) return 0.0;
    const double ma = std::accumulate(ra.begin(), ra.end(), 0.0) / n;
    const double mb = std::accumulate(rb.begin(), rb.end(), 0.0) / n;
    double sab = 0.0, saa = 0.0, sbb = 0.0;
    for (std::size_t i = 0; i < ra.size(); ++i) {
        sab += (ra[i] - ma) * (rb[i] - mb);
        saa += (ra[i] - ma) * (ra[i] - ma);
        sbb += (rb[i] - mb) * (rb[i] - mb);
    }
    return saa > 0.0 && sbb > 0.0 ? sab / std::sqrt(saa * sbb) : 0.0;
}

}  // namespace libfloor::test
