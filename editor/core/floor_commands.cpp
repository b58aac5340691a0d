// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/floor_commands.hpp"

#include <algorithm>

namespace libfloor::editor {

std::optional<std::size_t> floorIndex(const Building& building, const std::string& floorId) {
    for (std::size_t i = 0; i < building.floors.size(); ++i)
        if (building.floors[i].id == floorId) return i;
    return std::nullopt;
}

namespace {
ChangeEvent floorsEvent(const std::string& floorId) { return {ChangeEvent::Type::Floors, {}, {floorId}}; }
}  // namespace

AddFloorCommand::AddFloorCommand(Document& document, Floor floor, std::size_t index)
    : DocumentCommand(document, QStringLiteral("Add floor")), m_floor(std::move(floor)),
      m_index(std::min(index, document.building().floors.size())) {}

void AddFloorCommand::redo() {
    auto& floors = building().floors;
    floors.insert(floors.begin() + static_cast<std::ptrdiff_t>(m_index), m_floor);
    notify(floorsEvent(m_floor.id));
}

void AddFloorCommand::undo() {
    auto& floors = building().floors;
    floors.erase(floors.begin() + static_cast<std::ptrdiff_t>(m_index));
    notify(floorsEvent(m_floor.id));
}

RemoveFloorCommand::RemoveFloorCommand(Document& document, const std::string& floorId)
    : DocumentCommand(document, QStringLiteral("Remove floor")), m_floorId(floorId) {
    if (!floorIndex(document.building(), floorId)) setObsolete(true);
}

void RemoveFloorCommand::redo() {
    const auto index = floorIndex(building(), m_floorId);
    if (!index) return;
    auto& floors = building().floors;
    m_index = *index;
    m_floor = std::move(floors[m_index]);
    floors.erase(floors.begin() + static_cast<std::ptrdiff_t>(m_index));
    notify(floorsEvent(m_floorId));
}

void RemoveFloorCommand::undo() {
    if (!m_floor) return;
    auto& floors = building().floors;
    floors.insert(floors.begin() + static_cast<std::ptrdiff_t>(m_index), std::move(*m_floor));
    m_floor.reset();
    notify(floorsEvent(m_floorId));
}

MoveFloorCommand::MoveFloorCommand(Document& document, const std::string& floorId, std::size_t newIndex)
    : DocumentCommand(document, QStringLiteral("Reorder floors")), m_floorId(floorId), m_newIndex(newIndex) {
    const auto index = floorIndex(document.building(), floorId);
    const std::size_t count = document.building().floors.size();
    if (!index || newIndex >= count || *index == newIndex) setObsolete(true);
    else m_oldIndex = *index;
}

void MoveFloorCommand::redo() { move(m_oldIndex, m_newIndex); }
void MoveFloorCommand::undo() { move(m_newIndex, m_oldIndex); }

void MoveFloorCommand::move(std::size_t from, std::size_t to) {
    auto& floors = building().floors;
    if (from >= floors.size() || to >= floors.size()) return;
    Floor floor = std::move(floors[from]);
    floors.erase(floors.begin() + static_cast<std::ptrdiff_t>(from));
    floors.insert(floors.begin() + static_cast<std::ptrdiff_t>(to), std::move(floor));
    notify(floorsEvent(m_floorId));
}

RenameFloorCommand::RenameFloorCommand(Document& document, std::string from, std::string to, FloorReferences after)
    : DocumentCommand(document, QStringLiteral("Rename floor %1 to %2").arg(QString::fromStdString(from), QString::fromStdString(to))),
      m_from(std::move(from)), m_to(std::move(to)), m_before(captureFloorReferences(document.building())),
      m_after(std::move(after)) {
    if (!floorIndex(document.building(), m_from)) setObsolete(true);
}

void RenameFloorCommand::redo() { apply(m_from, m_to, m_after); }
void RenameFloorCommand::undo() { apply(m_to, m_from, m_before); }

void RenameFloorCommand::apply(const std::string& from, const std::string& to, const FloorReferences& references) {
    Floor* floor = findFloor(building(), from);
    if (!floor) return;
    floor->id = to;
    restoreFloorReferences(building(), references);
    notify({ChangeEvent::Type::Floors, {}, {from}, to});
}

}  // namespace libfloor::editor
