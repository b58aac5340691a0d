// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/element_kind.hpp"

#include <array>
#include <utility>

namespace libfloor::editor {
namespace {

constexpr std::array<std::pair<ElementKind, std::string_view>, 13> kNames{{
    {ElementKind::FloorPolygon, "floor-polygon"},
    {ElementKind::Wall, "wall"},
    {ElementKind::Door, "door"},
    {ElementKind::Window, "window"},
    {ElementKind::Room, "room"},
    {ElementKind::Poi, "poi"},
    {ElementKind::Stair, "stair"},
    {ElementKind::Elevator, "elevator"},
    {ElementKind::AccessPoint, "access-point"},
    {ElementKind::Beacon, "beacon"},
    {ElementKind::Reference, "reference"},
    {ElementKind::GroundTruth, "ground-truth"},
    {ElementKind::Walk, "walk"},
}};

constexpr std::array<ElementKind, 13> kAll{
    ElementKind::FloorPolygon, ElementKind::Wall,        ElementKind::Door,   ElementKind::Window,
    ElementKind::Room,         ElementKind::Poi,         ElementKind::Stair,  ElementKind::Elevator,
    ElementKind::AccessPoint,  ElementKind::Beacon,      ElementKind::Reference, ElementKind::GroundTruth,
    ElementKind::Walk,
};

}  // namespace

std::string_view toString(ElementKind kind) {
    for (const auto& [k, name] : kNames)
        if (k == kind) return name;
    return "unknown";
}

std::optional<ElementKind> elementKindFromString(std::string_view name) {
    for (const auto& [k, n] : kNames)
        if (n == name) return k;
    return std::nullopt;
}

std::span<const ElementKind> allElementKinds() { return kAll; }

ElementParent parentOf(ElementKind kind) {
    switch (kind) {
    case ElementKind::FloorPolygon:
    case ElementKind::Wall:
    case ElementKind::Room:
    case ElementKind::Poi: return ElementParent::Floor;
    case ElementKind::Door:
    case ElementKind::Window: return ElementParent::Wall;
    default: return ElementParent::Building;
    }
}

std::string_view idPrefix(ElementKind kind) {
    switch (kind) {
    case ElementKind::FloorPolygon: return "polygon";
    case ElementKind::AccessPoint: return "ap";
    case ElementKind::Reference: return "ref";
    case ElementKind::GroundTruth: return "gt";
    default: return toString(kind);
    }
}

}  // namespace libfloor::editor
