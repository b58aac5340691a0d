// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/id_allocator.hpp"

#include <libfloor/model/ids.hpp>

#include <charconv>

namespace libfloor::editor {
namespace {

// Splits "a-b-12" into ("a-b", 12); false when there is no numeric suffix.
bool splitNumber(const std::string& id, std::string& prefix, long long& number) {
    const std::size_t dash = id.rfind('-');
    if (dash == std::string::npos || dash + 1 >= id.size()) return false;
    const char* first = id.data() + dash + 1;
    const char* last = id.data() + id.size();
    const auto [ptr, ec] = std::from_chars(first, last, number);
    if (ec != std::errc() || ptr != last) return false;
    prefix = id.substr(0, dash);
    return true;
}

}  // namespace

IdAllocator::IdAllocator(const Building& building) {
    forEachElementId(building, [&](const std::string& id, const std::string&) {
        m_used.insert(id);
        std::string prefix;
        long long number = 0;
        if (splitNumber(id, prefix, number)) {
            long long& largest = m_largest[prefix];
            if (number > largest) largest = number;
        }
    });
}

std::string IdAllocator::next(std::string_view prefix) {
    auto it = m_largest.find(prefix);
    if (it == m_largest.end()) it = m_largest.emplace(std::string(prefix), 0).first;
    std::string id;
    do {
        id = std::string(prefix) + '-' + std::to_string(++it->second);
    } while (m_used.count(id));
    m_used.insert(id);
    return id;
}

std::string IdAllocator::prefixFor(const std::string& id, const std::string& fromFloor, const std::string& toFloor) {
    std::string prefix;
    long long number = 0;
    if (!splitNumber(id, prefix, number)) prefix = id;
    if (!fromFloor.empty() && fromFloor != toFloor && prefix.rfind(fromFloor + "-", 0) == 0)
        prefix = toFloor + prefix.substr(fromFloor.size());
    return prefix.empty() ? std::string("element") : prefix;
}

}  // namespace libfloor::editor
