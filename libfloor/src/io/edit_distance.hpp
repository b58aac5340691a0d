// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <span>
#include <string>
#include <string_view>

namespace libfloor {

// Levenshtein distance (insertions, deletions, substitutions; bytes).
std::size_t editDistance(std::string_view a, std::string_view b);

// The candidate closest to `word` when it is close enough to be a likely typo; empty otherwise.
std::string closestMatch(std::string_view word, std::span<const std::string_view> candidates);

}  // namespace libfloor
