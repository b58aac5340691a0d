// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Imported plans draw one corner several times, a few millimetres apart (each unit its own copy
// of a shared corner). Left as they are, such corners make walls shorter than validation's 1 cm
// minimum and slivers between neighbours. Every vertex given to one snapper is moved onto the
// first vertex it was given within the tolerance, so that copies of one corner become one point
// (GeoJSON: one snapper for the import; ILC: one per ring).

#include <libfloor/model/vec.hpp>

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace libfloor::geojson {

inline constexpr double kDefaultSnapTolerance = 0.02;  // m: below any wall or door width

class VertexSnapper {
public:
    explicit VertexSnapper(double tolerance) : m_tolerance(tolerance) {}

    // The representative within the tolerance nearest to `p` (the first one seen on a tie), or
    // `p` itself, which then becomes a representative.
    Vec2 snap(Vec2 p);
    double tolerance() const { return m_tolerance; }

private:
    std::array<long long, 2> cellOf(Vec2 p) const;

    double m_tolerance;
    std::map<std::array<long long, 2>, std::vector<Vec2>> m_cells;
};

// What is left of a ring after snapping: consecutive repeats and the closing repeat dropped.
std::vector<Vec2> snapRing(const std::vector<Vec2>& ring, VertexSnapper& snapper);

// Why a snapped ring cannot be a polygon ("it has 2 distinct corners", "it crosses itself"), or
// nothing when it can.
std::optional<std::string> ringDefect(const std::vector<Vec2>& ring);

}  // namespace libfloor::geojson
