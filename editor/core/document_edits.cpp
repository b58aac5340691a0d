// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/document_edits.hpp"

#include "core/add_elements_command.hpp"
#include "core/background_calibration.hpp"
#include "core/change_building_command.hpp"
#include "core/change_elements_command.hpp"
#include "core/change_floor_command.hpp"
#include "core/clipboard_json.hpp"
#include "core/element_properties.hpp"
#include "core/element_store.hpp"
#include "core/element_transform.hpp"
#include "core/floor_commands.hpp"
#include "core/remove_elements_command.hpp"

#include <libfloor/model/ids.hpp>

#include <QStringDecoder>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace libfloor::editor {
namespace {

QString q(const std::string& text) { return QString::fromStdString(text); }

QString countText(const char* verb, std::size_t count, ElementKind kind) {
    if (count == 1) return QStringLiteral("%1 %2").arg(QLatin1String(verb), q(std::string(toString(kind))));
    return QStringLiteral("%1 %2 elements").arg(QLatin1String(verb)).arg(count);
}

// Ids that exist, without doors/windows whose wall is in the list too (the wall carries them).
std::vector<PlacedElement> movable(const Building& building, const std::vector<std::string>& ids, QString& error) {
    std::vector<PlacedElement> elements;
    for (const std::string& id : ids) {
        auto placed = findElement(building, id);
        if (!placed) {
            error = QStringLiteral("There is no element '%1'.").arg(q(id));
            return {};
        }
        const ElementKind kind = kindOf(placed->value);
        if ((kind == ElementKind::Door || kind == ElementKind::Window) &&
            std::find(ids.begin(), ids.end(), placed->parentId) != ids.end())
            continue;
        elements.push_back(std::move(*placed));
    }
    return elements;
}

}  // namespace

QString addElement(Document& document, ElementValue value, const std::string& parentId, std::string* addedId) {
    const Building& building = document.building();
    const ElementKind kind = kindOf(value);
    if (idOf(value).empty()) {
        std::string prefix(idPrefix(kind));
        if (parentOf(kind) == ElementParent::Floor) prefix = parentId + '-' + prefix;
        if (parentOf(kind) == ElementParent::Wall) {
            const auto wall = findElement(building, parentId);
            if (wall) prefix = wall->parentId + '-' + prefix;
        }
        setId(value, makeUniqueId(building, prefix));
    }
    if (idInUse(building, idOf(value)))
        return QStringLiteral("The id '%1' is already used; choose another one.").arg(q(idOf(value)));
    std::size_t index = 0;
    std::string parent;
    switch (parentOf(kind)) {
    case ElementParent::Floor: {
        const Floor* floor = findFloor(building, parentId);
        if (!floor) return QStringLiteral("There is no floor '%1' to add the %2 to.").arg(q(parentId), q(std::string(toString(kind))));
        parent = parentId;
        index = kind == ElementKind::FloorPolygon ? floor->polygons.size()
                : kind == ElementKind::Wall       ? floor->walls.size()
                : kind == ElementKind::Room       ? floor->rooms.size()
                                                  : floor->pois.size();
        break;
    }
    case ElementParent::Wall: {
        const auto wall = findElement(building, parentId);
        const Wall* w = wall ? std::get_if<Wall>(&wall->value) : nullptr;
        if (!w) return QStringLiteral("There is no wall '%1' to put the %2 into.").arg(q(parentId), q(std::string(toString(kind))));
        parent = parentId;
        index = kind == ElementKind::Door ? w->doors.size() : w->windows.size();
        break;
    }
    case ElementParent::Building:
        index = std::numeric_limits<std::size_t>::max();  // insertElement clamps to the end
        break;
    }
    const QString text = countText("Add", 1, kind);
    if (addedId) *addedId = idOf(value);
    document.undoStack()->push(new AddElementsCommand(document, {{std::move(value), parent, index}}, text));
    return {};
}

QString removeElements(Document& document, const std::vector<std::string>& ids) {
    auto* command = new RemoveElementsCommand(document, ids, {});
    if (command->ids().empty()) {
        delete command;
        return QStringLiteral("Nothing to delete: none of the ids names an element.");
    }
    const auto first = findElement(document.building(), command->ids().front());
    command->setText(countText("Delete", command->ids().size(), kindOf(first->value)));
    document.undoStack()->push(command);
    return {};
}

QString setProperty(Document& document, const std::vector<std::string>& ids, const std::string& key,
                    const std::string& text, bool mergeable) {
    const Building& building = document.building();
    if (ids.empty()) return QStringLiteral("Nothing selected.");
    if (key == "id") {
        if (ids.size() != 1) return QStringLiteral("Ids are unique: change them one element at a time.");
        if (text != ids.front() && idInUse(building, text))
            return QStringLiteral("The id '%1' is already used; choose another one.").arg(q(text));
    }
    std::vector<ElementChange> changes;
    for (const std::string& id : ids) {
        const auto placed = findElement(building, id);
        if (!placed) return QStringLiteral("There is no element '%1'.").arg(q(id));
        ElementValue after = placed->value;
        if (std::string error = setElementProperty(after, key, text); !error.empty())
            return QStringLiteral("%1 '%2': %3").arg(q(std::string(toString(kindOf(after)))), q(id), q(error));
        if (!(after == placed->value)) changes.push_back({placed->value, std::move(after)});
    }
    if (changes.empty()) return {};
    const QString label = QStringLiteral("Change %1").arg(q(key));
    document.undoStack()->push(new ChangeElementsCommand(document, std::move(changes), label, mergeable));
    return {};
}

QString replaceElement(Document& document, const ElementValue& value, const QString& text, bool mergeable) {
    const auto placed = findElement(document.building(), idOf(value));
    if (!placed) return QStringLiteral("There is no element '%1'.").arg(q(idOf(value)));
    if (kindOf(placed->value) != kindOf(value)) return QStringLiteral("'%1' is of another kind.").arg(q(idOf(value)));
    if (placed->value == value) return {};
    document.undoStack()->push(new ChangeElementsCommand(document, {{placed->value, value}}, text, mergeable));
    return {};
}

QString moveElements(Document& document, const std::vector<std::string>& ids, Vec2 delta, bool mergeable) {
    QString error;
    const auto elements = movable(document.building(), ids, error);
    if (!error.isEmpty()) return error;
    if (elements.empty()) return QStringLiteral("Nothing to move.");
    std::vector<ElementChange> changes;
    for (const PlacedElement& element : elements)
        changes.push_back({element.value, translated(document.building(), element.value, delta)});
    const QString text = countText("Move", changes.size(), kindOf(changes.front().before));
    document.undoStack()->push(new ChangeElementsCommand(document, std::move(changes), text, mergeable));
    return {};
}

QString rotateElements(Document& document, const std::vector<std::string>& ids, double degrees,
                       std::optional<Vec2> centre, bool mergeable) {
    QString error;
    const auto elements = movable(document.building(), ids, error);
    if (!error.isEmpty()) return error;
    if (elements.empty()) return QStringLiteral("Nothing to rotate.");
    if (!centre) {
        Vec2 low{std::numeric_limits<double>::max(), std::numeric_limits<double>::max()};
        Vec2 high{-low.x, -low.y};
        for (const PlacedElement& element : elements)
            for (Vec2 p : outlinePoints(document.building(), element.value)) {
                low = {std::min(low.x, p.x), std::min(low.y, p.y)};
                high = {std::max(high.x, p.x), std::max(high.y, p.y)};
            }
        if (low.x > high.x) return QStringLiteral("Nothing to rotate.");
        centre = (low + high) * 0.5;
    }
    std::vector<ElementChange> changes;
    for (const PlacedElement& element : elements)
        changes.push_back({element.value, rotated(element.value, *centre, degrees)});
    const QString text = countText("Rotate", changes.size(), kindOf(changes.front().before));
    document.undoStack()->push(new ChangeElementsCommand(document, std::move(changes), text, mergeable));
    return {};
}

QString pasteElements(Document& document, const std::string& text, const std::string& floorId, Vec2 offset,
                      std::vector<std::string>* pastedIds) {
    PasteResult pasted = editor::pasteElements(document.building(), text, floorId, offset);
    if (!pasted.error.empty()) return q(pasted.error);
    if (pastedIds) {
        pastedIds->clear();
        for (const PlacedElement& element : pasted.elements) pastedIds->push_back(idOf(element.value));
    }
    const QString label = countText("Paste", pasted.elements.size(), kindOf(pasted.elements.front().value));
    document.undoStack()->push(new AddElementsCommand(document, std::move(pasted.elements), label));
    return {};
}

QString addFloor(Document& document, Floor floor, std::optional<std::size_t> index) {
    if (floor.id.empty()) floor.id = makeUniqueId(document.building(), "floor");
    if (idInUse(document.building(), floor.id))
        return QStringLiteral("The id '%1' is already used; choose another one for the floor.").arg(q(floor.id));
    const std::size_t at = index.value_or(document.building().floors.size());
    document.undoStack()->push(new AddFloorCommand(document, std::move(floor), at));
    return {};
}

QString removeFloor(Document& document, const std::string& floorId) {
    if (!findFloor(document.building(), floorId)) return QStringLiteral("There is no floor '%1'.").arg(q(floorId));
    document.undoStack()->push(new RemoveFloorCommand(document, floorId));
    return {};
}

QString moveFloor(Document& document, const std::string& floorId, std::size_t newIndex) {
    const auto index = floorIndex(document.building(), floorId);
    if (!index) return QStringLiteral("There is no floor '%1'.").arg(q(floorId));
    if (newIndex >= document.building().floors.size())
        return QStringLiteral("Position %1 is outside the %2 floors.").arg(newIndex).arg(document.building().floors.size());
    if (newIndex == *index) return {};
    document.undoStack()->push(new MoveFloorCommand(document, floorId, newIndex));
    return {};
}

QString setFloorProperty(Document& document, const std::string& floorId, const std::string& key,
                         const std::string& text, bool mergeable) {
    if (key == "id") return renameFloor(document, floorId, text);
    const Floor* floor = findFloor(document.building(), floorId);
    if (!floor) return QStringLiteral("There is no floor '%1'.").arg(q(floorId));
    FloorProperties properties = propertiesOf(*floor);
    if (std::string error = editor::setFloorProperty(properties, key, text); !error.empty())
        return QStringLiteral("floor '%1': %2").arg(q(floorId), q(error));
    if (properties == propertiesOf(*floor)) return {};
    document.undoStack()->push(new ChangeFloorCommand(document, floorId, std::move(properties),
                                                      QStringLiteral("Change floor %1").arg(q(key)), mergeable));
    return {};
}

QString renameFloor(Document& document, const std::string& floorId, const std::string& newId) {
    const Building& building = document.building();
    if (!findFloor(building, floorId)) return QStringLiteral("There is no floor '%1'.").arg(q(floorId));
    if (newId == floorId) return {};
    const QString refused = QStringLiteral("Floor '%1' cannot be renamed to '%2': ").arg(q(floorId), q(newId));
    if (newId.find_first_not_of(" \t") == std::string::npos) return refused + QStringLiteral("an id must not be empty.");
    QStringDecoder utf8(QStringDecoder::Utf8);
    const QString decoded = utf8(QByteArrayView(newId.data(), static_cast<qsizetype>(newId.size())));
    if (utf8.hasError()) return refused + QStringLiteral("the id is not valid UTF-8.");
    for (QChar c : decoded)
        if (c.category() == QChar::Other_Control)
            return refused + QStringLiteral("an id must not hold control characters (tabs, line breaks).");
    if (idInUse(building, newId)) return refused + QStringLiteral("the id is already used; choose another one.");
    std::string conflict;
    auto references = renamedFloorReferences(building, floorId, newId, &conflict);
    if (!references) return refused + q(conflict) + QStringLiteral("; remove one of the two offsets first.");
    document.undoStack()->push(new RenameFloorCommand(document, floorId, newId, std::move(*references)));
    return {};
}

QString setBuildingProperty(Document& document, const std::string& key, const std::string& text) {
    BuildingProperties properties = propertiesOf(document.building());
    if (std::string error = editor::setBuildingProperty(properties, key, text); !error.empty())
        return QStringLiteral("building: %1").arg(q(error));
    if (properties == propertiesOf(document.building())) return {};
    document.undoStack()->push(
        new ChangeBuildingCommand(document, std::move(properties), QStringLiteral("Change building %1").arg(q(key))));
    return {};
}

QString setFloorBackground(Document& document, const std::string& floorId, std::optional<FloorBackground> background) {
    const Floor* floor = findFloor(document.building(), floorId);
    if (!floor) return QStringLiteral("There is no floor '%1'.").arg(q(floorId));
    FloorProperties properties = propertiesOf(*floor);
    properties.background = std::move(background);
    const QString text = properties.background ? QStringLiteral("Set background") : QStringLiteral("Remove background");
    document.undoStack()->push(new ChangeFloorCommand(document, floorId, std::move(properties), text));
    return {};
}

QString calibrateFloorBackground(Document& document, const std::string& floorId, Vec2 first, Vec2 second,
                                 double distance) {
    const Floor* floor = findFloor(document.building(), floorId);
    if (!floor) return QStringLiteral("There is no floor '%1'.").arg(q(floorId));
    if (!floor->background) return QStringLiteral("Floor '%1' has no background to calibrate.").arg(q(floorId));
    if (floor->background->locked)
        return QStringLiteral("The background of floor '%1' is locked; unlock it (background.locked) to calibrate it.").arg(q(floorId));
    std::string error;
    auto calibrated = calibrateBackground(*floor->background, first, second, distance, &error);
    if (!calibrated) return QStringLiteral("Calibration of floor '%1': %2").arg(q(floorId), q(error));
    FloorProperties properties = propertiesOf(*floor);
    properties.background = std::move(*calibrated);
    document.undoStack()->push(
        new ChangeFloorCommand(document, floorId, std::move(properties), QStringLiteral("Calibrate background")));
    return {};
}

QString placeFloorBackgroundByGeoreference(Document& document, const std::string& floorId, GeoPosition southWest,
                                           GeoPosition northEast) {
    const Floor* floor = findFloor(document.building(), floorId);
    if (!floor) return QStringLiteral("There is no floor '%1'.").arg(q(floorId));
    if (!floor->background) return QStringLiteral("Floor '%1' has no background to place.").arg(q(floorId));
    if (floor->background->locked)
        return QStringLiteral("The background of floor '%1' is locked; unlock it (background.locked) to place it.").arg(q(floorId));
    std::string error;
    auto placed = placeBackgroundByGeoreference(*floor->background, document.building().georeference, southWest,
                                                northEast, &error);
    if (!placed) return QStringLiteral("Placing the background of floor '%1': %2").arg(q(floorId), q(error));
    FloorProperties properties = propertiesOf(*floor);
    properties.background = std::move(*placed);
    document.undoStack()->push(new ChangeFloorCommand(document, floorId, std::move(properties),
                                                      QStringLiteral("Place background by georeference")));
    return {};
}

namespace {

// The floor's unlocked background, or the reason it cannot be placed with the mouse.
const FloorBackground* movableBackground(const Document& document, const std::string& floorId, QString& error) {
    const Floor* floor = findFloor(document.building(), floorId);
    if (!floor) error = QStringLiteral("There is no floor '%1'.").arg(q(floorId));
    else if (!floor->background) error = QStringLiteral("Floor '%1' has no background to move.").arg(q(floorId));
    else if (floor->background->locked)
        error = QStringLiteral("The background of floor '%1' is locked; unlock it (background.locked) to move it.").arg(q(floorId));
    else return &*floor->background;
    return nullptr;
}

void pushBackground(Document& document, const std::string& floorId, FloorBackground background, const QString& text,
                    bool mergeable) {
    FloorProperties properties = propertiesOf(*findFloor(document.building(), floorId));
    properties.background = std::move(background);
    document.undoStack()->push(new ChangeFloorCommand(document, floorId, std::move(properties), text, mergeable));
}

}  // namespace

QString moveFloorBackground(Document& document, const std::string& floorId, Vec2 delta, bool mergeable) {
    QString error;
    const FloorBackground* current = movableBackground(document, floorId, error);
    if (!current) return error;
    FloorBackground moved = *current;
    moved.position = moved.position + delta;
    pushBackground(document, floorId, std::move(moved), QStringLiteral("Move background"), mergeable);
    return {};
}

QString rotateFloorBackground(Document& document, const std::string& floorId, double degrees, Vec2 centre,
                              bool mergeable) {
    QString error;
    const FloorBackground* current = movableBackground(document, floorId, error);
    if (!current) return error;
    FloorBackground turned = *current;
    const double a = degrees * std::numbers::pi / 180.0;
    const Vec2 r = turned.position - centre;
    turned.position = centre + Vec2{r.x * std::cos(a) - r.y * std::sin(a), r.x * std::sin(a) + r.y * std::cos(a)};
    turned.rotationDeg += degrees;
    pushBackground(document, floorId, std::move(turned), QStringLiteral("Rotate background"), mergeable);
    return {};
}

}  // namespace libfloor::editor
