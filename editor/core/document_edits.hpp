// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The editing operations the tools, panels and edit scripts share. Each pushes one undoable
// command (or nothing) onto the document's stack; a non-empty return value is the message for
// the operator when the edit cannot be made, and then nothing changed.

#include "core/document.hpp"
#include "core/element_value.hpp"

#include <libfloor/model/georeference.hpp>

#include <QString>

#include <optional>
#include <string>
#include <vector>

namespace libfloor::editor {

// Appends an element to its parent (a floor id, or a wall id for doors and windows; ignored
// for building elements). An empty id gets a fresh one from the kind's name.
QString addElement(Document& document, ElementValue value, const std::string& parentId,
                   std::string* addedId = nullptr);

QString removeElements(Document& document, const std::vector<std::string>& ids);

// Sets one property on every element in `ids` (all of them must have it). A new id must be free.
QString setProperty(Document& document, const std::vector<std::string>& ids, const std::string& key,
                    const std::string& text, bool mergeable = false);

// Replaces one element by a new value of the same kind (vertex drags, tool edits).
QString replaceElement(Document& document, const ElementValue& value, const QString& text, bool mergeable = false);

// Doors and windows whose wall moves too are carried by the wall.
QString moveElements(Document& document, const std::vector<std::string>& ids, Vec2 delta, bool mergeable = false);

// About `centre`, or the centre of the elements' bounding box when unset.
QString rotateElements(Document& document, const std::vector<std::string>& ids, double degrees,
                       std::optional<Vec2> centre = std::nullopt, bool mergeable = false);

// Pastes copied text (clipboard_json.hpp); `pastedIds` receives the new ids.
QString pasteElements(Document& document, const std::string& text, const std::string& floorId, Vec2 offset,
                      std::vector<std::string>* pastedIds = nullptr);

QString addFloor(Document& document, Floor floor, std::optional<std::size_t> index = std::nullopt);
QString removeFloor(Document& document, const std::string& floorId);
QString moveFloor(Document& document, const std::string& floorId, std::size_t newIndex);
// Key "id" renames the floor (renameFloor); the others are floor_properties.hpp's.
QString setFloorProperty(Document& document, const std::string& floorId, const std::string& key,
                         const std::string& text, bool mergeable = false);
// A new id for a floor, with every reference to it rewritten in one undo step. Refused: an empty
// id, one in use by a floor or element, one with control characters or invalid UTF-8, and a
// rename that would merge two per-floor offsets of one Wi-Fi model.
QString renameFloor(Document& document, const std::string& floorId, const std::string& newId);
// Keys: name, northAngle, groundAltitude, georeference.origin.{latitude,longitude,rotation}.
QString setBuildingProperty(Document& document, const std::string& key, const std::string& text);
QString setFloorBackground(Document& document, const std::string& floorId, std::optional<FloorBackground> background);
// A locked background is refused (the format's `locked`: not to be moved in the editor).
QString calibrateFloorBackground(Document& document, const std::string& floorId, Vec2 first, Vec2 second,
                                 double distance);
// Places the floor's background by the WGS-84 positions of its bottom-left and top-right
// corners (a north-up image) through the building's georeference; one undo step.
QString placeFloorBackgroundByGeoreference(Document& document, const std::string& floorId, GeoPosition southWest,
                                           GeoPosition northEast);
// Mouse placement of an unlocked background: a shift, and a counter-clockwise turn about
// `centre`. A drag passes mergeable = false on its first step only, so it is one undo step.
QString moveFloorBackground(Document& document, const std::string& floorId, Vec2 delta, bool mergeable = false);
QString rotateFloorBackground(Document& document, const std::string& floorId, double degrees, Vec2 centre,
                              bool mergeable = false);

}  // namespace libfloor::editor
