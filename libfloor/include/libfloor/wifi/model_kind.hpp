// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The signal-strength model strategies of the thesis (Table 6.13), by the names they carry in
// WifiModelParams::model, in reports and on the command line (docs/wifi-models.md maps them to
// the thesis's oELD, oLD, oLDC, oLDCW, oLDCPF and oLDCPFi).

#include <optional>
#include <span>
#include <string_view>

namespace libfloor {

enum class WifiModelKind {
    EmpiricLd,             // "eld-empiric" (oELD): known positions, P0/γ/attenuations given, not fitted
    Ld,                    // "ld" (oLD): log-distance (2.87)
    Ldc,                   // "ldc" (oLDC): plus one attenuation per floor slab crossed
    Ldcw,                  // "ldcw" (oLDCW): plus one attenuation per wall material crossed
    LdcPerFloor,           // "ldc-per-floor" (oLDCPF): one LDC set per floor region
    LdcPerFloorInside,     // "ldc-per-floor-inside" (oLDCPFi): the same, AP kept inside the building
};

// Which obstacles and fitting rules a kind uses.
struct WifiModelTraits {
    bool slabs = false;          // counts floor/ceiling slabs crossed
    bool walls = false;          // counts walls crossed, per material
    bool perFloor = false;       // one parameter set per floor region
    bool insideBuilding = false; // estimated positions are kept inside the building
    bool fitted = true;          // false: parameters are given, not fitted to references
};

std::string_view toString(WifiModelKind kind);
std::optional<WifiModelKind> wifiModelKindFromString(std::string_view name);
std::span<const WifiModelKind> allWifiModelKinds();
WifiModelTraits traitsOf(WifiModelKind kind);

}  // namespace libfloor
