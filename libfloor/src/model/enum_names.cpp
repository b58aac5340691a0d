// SPDX-License-Identifier: GPL-3.0-or-later
#include <libfloor/model/enum_names.hpp>

#include <array>
#include <cstddef>

namespace libfloor {
namespace {

// Names in declaration order; the index is the enum's value.
constexpr std::array<std::string_view, 2> kPolygonRole{"add", "remove"};
constexpr std::array<std::string_view, 8> kWallMaterial{
    "concrete", "brick", "drywall", "wood", "glass", "metallized-glass", "metal", "unknown"};
constexpr std::array<std::string_view, 4> kWallKind{"wall", "partition", "handrail", "pillar"};
constexpr std::array<std::string_view, 3> kWallJoin{"miter", "through", "butt"};
constexpr std::array<std::string_view, 5> kDoorKind{"swing", "double-swing", "sliding", "revolving", "opening"};
constexpr std::array<std::string_view, 3> kStairKind{"stair", "escalator", "ramp"};
constexpr std::array<std::string_view, 3> kEscalatorDirection{"up", "down", "reversible"};

template <typename Enum> struct Names;
template <> struct Names<PolygonRole> { static constexpr const auto& list = kPolygonRole; };
template <> struct Names<WallMaterial> { static constexpr const auto& list = kWallMaterial; };
template <> struct Names<WallKind> { static constexpr const auto& list = kWallKind; };
template <> struct Names<WallJoin> { static constexpr const auto& list = kWallJoin; };
template <> struct Names<DoorKind> { static constexpr const auto& list = kDoorKind; };
template <> struct Names<StairKind> { static constexpr const auto& list = kStairKind; };
template <> struct Names<EscalatorDirection> { static constexpr const auto& list = kEscalatorDirection; };

template <typename Enum>
std::string_view nameOf(Enum value) {
    const auto index = static_cast<std::size_t>(value);
    return index < Names<Enum>::list.size() ? Names<Enum>::list[index] : std::string_view{"?"};
}

}  // namespace

std::string_view toString(PolygonRole value) { return nameOf(value); }
std::string_view toString(WallMaterial value) { return nameOf(value); }
std::string_view toString(WallKind value) { return nameOf(value); }
std::string_view toString(WallJoin value) { return nameOf(value); }
std::string_view toString(DoorKind value) { return nameOf(value); }
std::string_view toString(StairKind value) { return nameOf(value); }
std::string_view toString(EscalatorDirection value) { return nameOf(value); }

template <typename Enum>
std::optional<Enum> enumFromString(std::string_view name) {
    const auto& list = Names<Enum>::list;
    for (std::size_t i = 0; i < list.size(); ++i) {
        if (list[i] == name) return static_cast<Enum>(i);
    }
    return std::nullopt;
}

template <typename Enum>
std::span<const std::string_view> enumNames() {
    return {Names<Enum>::list.data(), Names<Enum>::list.size()};
}

#define LIBFLOOR_INSTANTIATE(Enum)                                              \
    template std::optional<Enum> enumFromString<Enum>(std::string_view name); \
    template std::span<const std::string_view> enumNames<Enum>();
LIBFLOOR_INSTANTIATE(PolygonRole)
LIBFLOOR_INSTANTIATE(WallMaterial)
LIBFLOOR_INSTANTIATE(WallKind)
LIBFLOOR_INSTANTIATE(WallJoin)
LIBFLOOR_INSTANTIATE(DoorKind)
LIBFLOOR_INSTANTIATE(StairKind)
LIBFLOOR_INSTANTIATE(EscalatorDirection)
#undef LIBFLOOR_INSTANTIATE

}  // namespace libfloor
