// SPDX-License-Identifier: GPL-3.0-or-later
#include "gui/plan_label.hpp"

#include <QBrush>
#include <QPainter>

namespace libfloor::editor {
namespace {

constexpr double kPadX = 2.0, kPadY = 1.0;

}  // namespace

PlanLabel::PlanLabel(const QString& text, const QColor& colour) : QGraphicsSimpleTextItem(text) {
    setBrush(colour);
    // Pixels, not metres: the text keeps its size when zooming.
    setFlag(QGraphicsItem::ItemIgnoresTransformations);
    setPixelOffset({});
}

void PlanLabel::setPixelOffset(QPointF offset) {
    const QRectF box = boundingRect();
    // Ignoring transformations, the item's own transform is in pixels.
    setTransform(QTransform::fromTranslate(offset.x() - box.center().x(), offset.y() - box.center().y()));
}

QRectF PlanLabel::boundingRect() const {
    return QGraphicsSimpleTextItem::boundingRect().adjusted(-kPadX, -kPadY, kPadX, kPadY);
}

QPainterPath PlanLabel::shape() const {
    QPainterPath path;
    path.addRect(boundingRect());
    return path;
}

void PlanLabel::paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) {
    painter->save();
    painter->setPen(Qt::NoPen);
    painter->setBrush(QColor(255, 255, 255, 185));
    painter->drawRoundedRect(boundingRect(), 3.0, 3.0);
    painter->restore();
    QGraphicsSimpleTextItem::paint(painter, option, widget);
}

}  // namespace libfloor::editor
