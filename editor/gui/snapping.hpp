// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Where a click lands while drawing: on a wall or polygon corner, a wall's midpoint, a wall's
// centre line, a 15° step from the previous point, or the metric grid, in that order of
// preference. Ctrl held while clicking turns snapping off.

#include <libfloor/model/building.hpp>

#include <optional>
#include <string>
#include <vector>

namespace libfloor::editor {

struct SnapSettings {
    bool enabled = true;
    bool grid = true;
    double gridStep = 0.1;  // metres
    bool endpoints = true;
    bool midpoints = true;
    bool wallLines = true;
    bool angles = true;
    double angleStep = 15.0;  // degrees; 45 and 90 are multiples
};

enum class SnapKind { None, Grid, Endpoint, Midpoint, WallLine, Angle };

struct SnapResult {
    Vec2 point;
    SnapKind kind = SnapKind::None;
};

// `tolerance` in metres (the view converts its pick radius); `anchor` is the previous point of
// the line being drawn; elements in `ignore` (the ones being moved) are not snapped to.
SnapResult snapPoint(const Building& building, const std::string& floorId, Vec2 raw, double tolerance,
                     const SnapSettings& settings, std::optional<Vec2> anchor = std::nullopt,
                     const std::vector<std::string>& ignore = {});

const char* toString(SnapKind kind);

}  // namespace libfloor::editor
