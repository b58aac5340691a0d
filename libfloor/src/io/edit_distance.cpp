// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/edit_distance.hpp"

#include <algorithm>
#include <cctype>
#include <vector>

namespace libfloor {

std::size_t editDistance(std::string_view a, std::string_view b) {
    std::vector<std::size_t> previous(b.size() + 1);
    std::vector<std::size_t> current(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) previous[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        current[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t substitution = previous[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
            current[j] = std::min({previous[j] + 1, current[j - 1] + 1, substitution});
        }
        std::swap(previous, current);
    }
    return previous[b.size()];
}

std::string closestMatch(std::string_view word, std::span<const std::string_view> candidates) {
    // Keys are short; a long unknown word is not a typo of any of them, and comparing it
    // would cost time on hostile input.
    if (word.size() > 64) return {};
    std::string lowered(word);
    for (char& c : lowered) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    std::string best;
    std::size_t bestDistance = 0;
    for (std::string_view candidate : candidates) {
        std::string loweredCandidate(candidate);
        for (char& c : loweredCandidate) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        // Case slips ("Thickness") count as one edit.
        std::size_t distance = editDistance(lowered, loweredCandidate);
        if (distance == 0 && word != candidate) distance = 1;
        const std::size_t allowed = std::max<std::size_t>(1, std::min<std::size_t>(3, candidate.size() / 3));
        if (distance <= allowed && (best.empty() || distance < bestDistance)) {
            best = std::string(candidate);
            bestDistance = distance;
        }
    }
    return best;
}

}  // namespace libfloor
