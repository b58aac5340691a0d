// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The fitted Wi-Fi model entries of an access point as one line of text, for the property
// panel and edit scripts (the AP's property "models"):
//
//   ldc: p0=-41.2, gamma=2.3, floor=-14.1, wall.concrete=-6; ld: p0=-40, gamma=2
//
// Entries are separated by ';'. Each starts with the model kind and ':', then key=value pairs:
// p0 (txPower, dBm), gamma (path-loss exponent), floor (floorAttenuation, dB per slab),
// wall.<material> (wallAttenuation: a wall material or "door", dB), region (the floor id of a
// per-floor set). A key left out takes its default (p0 -40, gamma 2, floor 0, no walls, no
// region). An empty text removes every entry.
//
// Fields the text does not show (the estimated position and its floor, rmse, observations and
// perFloorOffset) are kept: when the number of entries is unchanged, entry i keeps the hidden
// fields of the old entry i; otherwise the n-th entry of a kind and region keeps those of the
// n-th old entry of that kind and region (so removing one entry keeps the others intact).

#include <libfloor/model/building.hpp>

#include <string>
#include <string_view>
#include <vector>

namespace libfloor::editor {

std::string formatWifiModels(const std::vector<WifiModelParams>& models);

// Reads `text` against the current entries. Returns "" and sets `out`, or a message naming the
// entry (1-based) and what is wrong; `out` is then unchanged. A model kind must be one of
// libfloor's kinds, a wall material one of the format's (or "door"), unless the access point's
// models already use that name: a file's odd names never block editing the other values.
std::string parseWifiModels(std::string_view text, const std::vector<WifiModelParams>& current,
                            std::vector<WifiModelParams>& out);

}  // namespace libfloor::editor
