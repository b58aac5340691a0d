// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Adding, removing and reordering whole floors (with everything on them).

#include "core/document.hpp"
#include "core/floor_references.hpp"

#include <cstddef>
#include <optional>
#include <string>

namespace libfloor::editor {

class AddFloorCommand : public DocumentCommand {
public:
    AddFloorCommand(Document& document, Floor floor, std::size_t index);
    void redo() override;
    void undo() override;

private:
    Floor m_floor;
    std::size_t m_index;
};

// Elements elsewhere that name the floor (stairs, elevators, radio) keep the id; validation
// then reports them until they are fixed or the floor is restored.
class RemoveFloorCommand : public DocumentCommand {
public:
    RemoveFloorCommand(Document& document, const std::string& floorId);
    void redo() override;
    void undo() override;

private:
    std::string m_floorId;
    std::optional<Floor> m_floor;
    std::size_t m_index = 0;
};

class MoveFloorCommand : public DocumentCommand {
public:
    MoveFloorCommand(Document& document, const std::string& floorId, std::size_t newIndex);
    void redo() override;
    void undo() override;

private:
    void move(std::size_t from, std::size_t to);

    std::string m_floorId;
    std::size_t m_oldIndex = 0;
    std::size_t m_newIndex;
};

// Gives a floor a new id and rewrites every reference to it (floor_references.hpp); element ids
// stay as they are. `after` comes from renamedFloorReferences; undo restores the captured values.
class RenameFloorCommand : public DocumentCommand {
public:
    RenameFloorCommand(Document& document, std::string from, std::string to, FloorReferences after);
    void redo() override;
    void undo() override;

private:
    void apply(const std::string& from, const std::string& to, const FloorReferences& references);

    std::string m_from;
    std::string m_to;
    FloorReferences m_before;
    FloorReferences m_after;
};

// Index of a floor in the building's order, nullopt when unknown.
std::optional<std::size_t> floorIndex(const Building& building, const std::string& floorId);

}  // namespace libfloor::editor
