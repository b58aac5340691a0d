// SPDX-License-Identifier: GPL-3.0-or-later
#include <libfloor/wifi/model_kind.hpp>

#include <array>
#include <cstddef>

namespace libfloor {
namespace {

constexpr std::array<WifiModelKind, 6> kKinds{
    WifiModelKind::EmpiricLd, WifiModelKind::Ld,          WifiModelKind::Ldc,
    WifiModelKind::Ldcw,      WifiModelKind::LdcPerFloor, WifiModelKind::LdcPerFloorInside};
constexpr std::array<std::string_view, 6> kNames{
    "eld-empiric", "ld", "ldc", "ldcw", "ldc-per-floor", "ldc-per-floor-inside"};

}  // namespace

std::string_view toString(WifiModelKind kind) {
    const auto index = static_cast<std::size_t>(kind);
    return index < kNames.size() ? kNames[index] : std::string_view{"?"};
}

std::optional<WifiModelKind> wifiModelKindFromString(std::string_view name) {
    for (std::size_t i = 0; i < kNames.size(); ++i) {
        if (kNames[i] == name) return kKinds[i];
    }
    return std::nullopt;
}

std::span<const WifiModelKind> allWifiModelKinds() { return {kKinds.data(), kKinds.size()}; }

WifiModelTraits traitsOf(WifiModelKind kind) {
    switch (kind) {
        case WifiModelKind::EmpiricLd:
            return {.slabs = true, .walls = true, .perFloor = false, .insideBuilding = false, .fitted = false};
        case WifiModelKind::Ld: return {};
        case WifiModelKind::Ldc: return {.slabs = true};
        case WifiModelKind::Ldcw: return {.slabs = true, .walls = true};
        case WifiModelKind::LdcPerFloor: return {.slabs = true, .perFloor = true};
        case WifiModelKind::LdcPerFloorInside: return {.slabs = true, .perFloor = true, .insideBuilding = true};
    }
    return {};
}

}  // namespace libfloor
