// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Every place outside the floors themselves where the building names a floor by id: stair
// lower/upper floors, elevator stops, the floor of access points (and of their models'
// estimated positions, their regions and per-floor offset keys), beacons, references, walks
// and ground-truth points. Renaming a floor rewrites them; undo puts the captured values back.

#include <libfloor/model/building.hpp>

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace libfloor::editor {

// The floor ids as they stand, in a fixed visiting order. Only meaningful for the building it
// was captured from, with the same elements (commands on one undo stack guarantee that).
struct FloorReferences {
    std::vector<std::string> ids;
    std::vector<std::map<std::string, double>> perFloorOffsets;
    friend bool operator==(const FloorReferences&, const FloorReferences&) = default;
};

FloorReferences captureFloorReferences(const Building& building);
void restoreFloorReferences(Building& building, const FloorReferences& references);

// The references with every `from` replaced by `to`. Empty when an access point's model already
// has per-floor offsets for both ids (they would merge); `conflict` then names it.
std::optional<FloorReferences> renamedFloorReferences(const Building& building, const std::string& from,
                                                      const std::string& to, std::string* conflict);

}  // namespace libfloor::editor
