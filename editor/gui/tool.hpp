// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// A way of working with the mouse in a floor view (select, draw walls, place points, ...).
// The view forwards its events with the point already converted to the building frame; the
// tool draws its rubber lines through FloorView::setPreview and edits only through the
// document's operations (core/document_edits.hpp).

#include <libfloor/model/vec.hpp>

#include <QObject>
#include <QString>

#include <optional>

class QKeyEvent;
class QMouseEvent;

namespace libfloor::editor {

class FloorView;

struct ToolEvent {
    Vec2 raw;         // under the mouse, building frame
    Vec2 snapped;     // after snapping (raw when Ctrl is held)
    Qt::MouseButton button = Qt::NoButton;
    Qt::KeyboardModifiers modifiers;
};

class Tool : public QObject {
    Q_OBJECT
public:
    explicit Tool(QString name, QObject* parent = nullptr) : QObject(parent), m_name(std::move(name)) {}

    const QString& name() const { return m_name; }

    virtual void activate(FloorView* view) { m_view = view; }
    virtual void deactivate();

    virtual void mousePressed(const ToolEvent&) {}
    virtual void mouseMoved(const ToolEvent&) {}
    virtual void mouseReleased(const ToolEvent&) {}
    virtual void mouseDoubleClicked(const ToolEvent&) {}
    // True when the tool used the key.
    virtual bool keyPressed(QKeyEvent*) { return false; }

    // Whether the view should snap points for this tool, and show where they snap to.
    virtual bool wantsSnapping() const { return true; }
    virtual bool showsSnapMarker() const { return true; }
    // The point the next one is drawn from (angle snapping), if any.
    virtual std::optional<Vec2> anchor() const { return std::nullopt; }

signals:
    void status(const QString& message);

protected:
    FloorView* view() const { return m_view; }

private:
    QString m_name;
    FloorView* m_view = nullptr;
};

}  // namespace libfloor::editor
