// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The names enums carry in files, messages and command-line options: kebab-case, stable.

#include <libfloor/model/building.hpp>

#include <optional>
#include <span>
#include <string_view>

namespace libfloor {

std::string_view toString(PolygonRole value);
std::string_view toString(WallMaterial value);
std::string_view toString(WallKind value);
std::string_view toString(WallJoin value);
std::string_view toString(DoorKind value);
std::string_view toString(StairKind value);
std::string_view toString(EscalatorDirection value);

// Parse a name; nullopt when it is not one of the enum's names.
template <typename Enum>
std::optional<Enum> enumFromString(std::string_view name);

// All names of an enum, in declaration order (for messages such as "expected one of ...").
template <typename Enum>
std::span<const std::string_view> enumNames();

}  // namespace libfloor
