// SPDX-License-Identifier: GPL-3.0-or-later
#include "gui/label_placement.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <unordered_map>

namespace libfloor::editor {
namespace {

constexpr double kCellPixels = 64.0;
constexpr double kGapPixels = 2.0;  // labels closer than this read as one
// A marker bigger than this on screen cannot be dodged by moving a label a line up or down.
constexpr double kLargestDodgedMarkerPixels = 256.0;

// Rectangles in view pixels, bucketed by the grid cells they touch.
class RectGrid {
public:
    bool intersects(const QRectF& rect) const {
        bool hit = false;
        forCells(rect, [&](std::int64_t key) {
            const auto bucket = m_cells.find(key);
            if (bucket == m_cells.end()) return;
            for (std::size_t index : bucket->second)
                if (m_rects[index].intersects(rect)) hit = true;
        });
        return hit;
    }
    void insert(const QRectF& rect) {
        const std::size_t index = m_rects.size();
        m_rects.push_back(rect);
        forCells(rect, [&](std::int64_t key) { m_cells[key].push_back(index); });
    }

private:
    template <typename Visit>
    static void forCells(const QRectF& rect, Visit visit) {
        // Clamped so that absurd coordinates cannot overflow the key.
        const auto cell = [](double pixels) {
            return static_cast<std::int64_t>(std::clamp(std::floor(pixels / kCellPixels), -1e9, 1e9));
        };
        const std::int64_t x0 = cell(rect.left()), x1 = cell(rect.right());
        const std::int64_t y0 = cell(rect.top()), y1 = cell(rect.bottom());
        for (std::int64_t y = y0; y <= y1; ++y)
            for (std::int64_t x = x0; x <= x1; ++x) visit(y * 4'000'000'001LL + x);
    }

    std::vector<QRectF> m_rects;
    std::unordered_map<std::int64_t, std::vector<std::size_t>> m_cells;
};

bool finite(const QRectF& rect) {
    return std::isfinite(rect.left()) && std::isfinite(rect.top()) && std::isfinite(rect.right()) && std::isfinite(rect.bottom());
}

}  // namespace

std::vector<LabelPlacement> placeLabels(const std::vector<LabelRequest>& labels, const std::vector<QRectF>& markers,
                                        const QTransform& sceneToView) {
    RectGrid obstacles;
    for (const QRectF& marker : markers) {
        const QRectF rect = sceneToView.mapRect(marker);
        if (finite(rect) && rect.width() <= kLargestDodgedMarkerPixels && rect.height() <= kLargestDodgedMarkerPixels)
            obstacles.insert(rect);
    }
    std::vector<std::size_t> order(labels.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return labels[a].priority < labels[b].priority; });

    RectGrid placed;
    std::vector<LabelPlacement> result(labels.size());
    for (std::size_t index : order) {
        const LabelRequest& label = labels[index];
        if (!label.area.isEmpty()) {
            const QRectF area = sceneToView.mapRect(QRectF(QPointF(0, 0), label.area));
            if (label.size.width() > 2.0 * area.width() || label.size.height() > area.height()) continue;
        }
        const QPointF centre = sceneToView.map(label.anchor);
        const QSizeF padded(label.size.width() + kGapPixels, label.size.height() + kGapPixels);
        const auto rectAt = [&](QPointF offset) {
            const QPointF c = centre + offset;
            return QRectF(c.x() - padded.width() / 2, c.y() - padded.height() / 2, padded.width(), padded.height());
        };
        const QPointF* chosen = nullptr;   // free of labels and markers
        const QPointF* fallback = nullptr;  // free of labels only
        for (const QPointF& offset : label.offsets) {
            const QRectF rect = rectAt(offset);
            if (!finite(rect) || placed.intersects(rect)) continue;
            if (!fallback) fallback = &offset;
            if (!obstacles.intersects(rect)) {
                chosen = &offset;
                break;
            }
        }
        if (!chosen) chosen = fallback;
        if (!chosen) continue;
        result[index] = {true, *chosen};
        placed.insert(rectAt(*chosen));
    }
    return result;
}

}  // namespace libfloor::editor
