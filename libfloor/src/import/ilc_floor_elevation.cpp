// SPDX-License-Identifier: GPL-3.0-or-later
#include "ilc_floor_elevation.hpp"

#include <nlohmann/json.hpp>

#include <charconv>
#include <cmath>

namespace libfloor {

namespace {

// A storey number without sign or leading zero ("F0", "F01" and "F-1" are not floor names).
std::optional<int> storeyNumber(std::string_view digits) {
    if (digits.empty() || digits.front() < '1' || digits.front() > '9') return std::nullopt;
    int number = 0;
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), number);
    if (ec != std::errc{} || end != digits.data() + digits.size() || number > 999) return std::nullopt;
    return number;
}

bool isLetter(char c, char upper) { return c == upper || c == upper + ('a' - 'A'); }

std::optional<long long> wholeNumber(const nlohmann::json& value) {
    if (value.is_number_integer()) return value.get<long long>();
    if (value.is_number_float()) {
        const double v = value.get<double>();
        if (std::isfinite(v) && v == std::floor(v) && std::abs(v) <= 999.0) return static_cast<long long>(v);
    }
    return std::nullopt;
}

}  // namespace

std::optional<double> ilcFloorElevation(std::string_view floorName, double floorHeight) {
    if (floorName == "G" || floorName == "g" || floorName == "GF" || floorName == "gf") return 0.0;
    if (floorName.size() < 2) return std::nullopt;
    const char first = floorName.front();
    const char last = floorName.back();
    if (const std::optional<int> k = storeyNumber(floorName.substr(1))) {
        if (isLetter(first, 'F') || isLetter(first, 'L')) return (*k - 1) * floorHeight;
        if (isLetter(first, 'B')) return -*k * floorHeight;
    }
    if (const std::optional<int> k = storeyNumber(floorName.substr(0, floorName.size() - 1))) {
        if (isLetter(last, 'F')) return (*k - 1) * floorHeight;
        if (isLetter(last, 'B')) return -*k * floorHeight;
    }
    return std::nullopt;
}

std::optional<FloorElevationSource> ilcFloorElevationFromProperties(const nlohmann::json& properties, double floorHeight) {
    if (!properties.is_object()) return std::nullopt;
    if (const auto it = properties.find("floor_num"); it != properties.end()) {
        if (const std::optional<long long> n = wholeNumber(*it); n && *n != 0) {
            return FloorElevationSource{static_cast<double>(*n > 0 ? *n - 1 : *n) * floorHeight, "floor_num"};
        }
    }
    for (const char* key : {"ordinal", "level"}) {
        if (const auto it = properties.find(key); it != properties.end()) {
            if (const std::optional<long long> n = wholeNumber(*it)) return FloorElevationSource{static_cast<double>(*n) * floorHeight, key};
        }
    }
    for (const char* key : {"floor", "level", "name"}) {
        if (const auto it = properties.find(key); it != properties.end() && it->is_string()) {
            if (const std::optional<double> e = ilcFloorElevation(it->get<std::string>(), floorHeight)) return FloorElevationSource{*e, key};
        }
    }
    return std::nullopt;
}

}  // namespace libfloor
