// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Which plan labels to show at a zoom so that none covers another. Labels keep their size in
// pixels whatever the zoom (they ignore the view's scaling), so at a small zoom labels of nearby
// elements pile up: they are placed in priority order (rooms, then points of interest, access
// points, beacons) and a label that would overlap one already placed is hidden. A label may have
// several positions to try (a room's name dodges the markers in the room); markers are soft
// obstacles: a position that covers one is taken only when no free position is left. A room's
// name waits until the room is big enough on screen to hold it.
// Plain data in, plain data out, so that it is testable without a view; a grid of buckets keeps
// it near linear for thousands of labels.

#include <QPointF>
#include <QRectF>
#include <QSizeF>
#include <QTransform>

#include <vector>

namespace libfloor::editor {

struct LabelRequest {
    QPointF anchor;                // scene point the label belongs to
    QSizeF size;                   // pixels
    std::vector<QPointF> offsets;  // pixel offsets of the label's centre from the anchor, best first
    int priority = 0;              // lower is placed first; equal priorities keep their order
    // The scene size of the area the label names (a room): a label wider than twice the area or
    // taller than it on screen is hidden, as it would be read as naming its neighbours. Empty: any.
    QSizeF area;
};

struct LabelPlacement {
    bool visible = false;
    QPointF offset;  // the chosen entry of the request's offsets (pixels)
};

// One placement per request, in the requests' order. `markers` are scene rectangles that labels
// should rather not cover; `sceneToView` is the view's transform (scene to pixels).
std::vector<LabelPlacement> placeLabels(const std::vector<LabelRequest>& labels, const std::vector<QRectF>& markers,
                                        const QTransform& sceneToView);

}  // namespace libfloor::editor
