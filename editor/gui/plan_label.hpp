// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// A label of the plan: text in pixels whatever the zoom, on a light translucent plate so that it
// stays readable over walls, the navigation mesh and the heatmap. Where it sits is decided by
// placeLabels (label_placement.hpp): the scene moves it by a pixel offset or hides it.

#include <QGraphicsSimpleTextItem>

namespace libfloor::editor {

class PlanLabel : public QGraphicsSimpleTextItem {
public:
    PlanLabel(const QString& text, const QColor& colour);

    // The text's size in pixels, plate included.
    QSizeF pixelSize() const { return boundingRect().size(); }
    // Centres the label at its position (a scene point) plus `offset` pixels.
    void setPixelOffset(QPointF offset);

    QRectF boundingRect() const override;
    QPainterPath shape() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;
};

}  // namespace libfloor::editor
