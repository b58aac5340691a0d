// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The building frame has y up, Qt's scene y down: scene = (x, -y), one scene unit per metre.

#include <libfloor/model/vec.hpp>

#include <QPointF>
#include <QPolygonF>

#include <vector>

namespace libfloor::editor {

inline QPointF toScene(Vec2 p) { return {p.x, -p.y}; }
inline Vec2 fromScene(QPointF p) { return {p.x(), -p.y()}; }

inline QPolygonF toScene(const std::vector<Vec2>& points) {
    QPolygonF polygon;
    for (Vec2 p : points) polygon << toScene(p);
    return polygon;
}

}  // namespace libfloor::editor
