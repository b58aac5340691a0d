// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/routing/route_places.hpp>

#include "decimal_text.hpp"

#include <libfloor_rt/number_format.hpp>

#include <charconv>
#include <cmath>
#include <vector>

namespace libfloor::rt {
namespace {

std::string lower(std::string_view s) {
    std::string out(s);
    for (char& c : out)
        if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
    return out;
}

std::string_view trim(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
    return s;
}

bool parseNumber(std::string_view s, double& value) {
    s = trim(s);
    if (!s.empty() && s.front() == '+') s.remove_prefix(1);
    return decimal::parseWhole(s, value) && std::isfinite(value);
}

std::string floorText(std::span<const BundleFloor> floors, int floor) {
    if (floor >= 0 && static_cast<std::size_t>(floor) < floors.size())
        return "floor '" + (floors[floor].name.empty() ? floors[floor].id : floors[floor].name) + "'";
    return "floor " + std::to_string(floor);
}

}  // namespace

int resolveFloor(std::string_view text, std::span<const BundleFloor> floors) {
    text = trim(text);
    for (std::size_t i = 0; i < floors.size(); ++i)
        if (floors[i].id == text) return static_cast<int>(i);
    for (std::size_t i = 0; i < floors.size(); ++i)
        if (lower(floors[i].name) == lower(text) || lower(floors[i].id) == lower(text)) return static_cast<int>(i);
    int index = -1;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), index);
    if (error == std::errc() && end == text.data() + text.size() && index >= 0 && static_cast<std::size_t>(index) < floors.size())
        return index;
    return -1;
}

ResolvedEndpoint resolveRouteEndpoint(std::string_view text, std::span<const BundlePlace> places, std::span<const BundleFloor> floors) {
    ResolvedEndpoint result;
    text = trim(text);
    if (text.empty()) {
        result.message = "an empty endpoint: give X,Y,FLOOR or the name of a room or point of interest";
        return result;
    }
    // Coordinates: exactly three comma-separated fields, the first two numbers.
    std::vector<std::string_view> fields;
    for (std::size_t begin = 0;;) {
        const std::size_t comma = text.find(',', begin);
        fields.push_back(text.substr(begin, comma == std::string_view::npos ? std::string_view::npos : comma - begin));
        if (comma == std::string_view::npos) break;
        begin = comma + 1;
    }
    double x = 0.0, y = 0.0;
    if (fields.size() == 3 && parseNumber(fields[0], x) && parseNumber(fields[1], y)) {
        const int floor = resolveFloor(fields[2], floors);
        if (floor < 0) {
            std::string known;
            for (std::size_t i = 0; i < floors.size(); ++i) known += (i ? ", " : "") + std::to_string(i) + " '" + floors[i].id + "'";
            result.message = "unknown floor '" + std::string(trim(fields[2])) + "' in '" + std::string(text) + "' (floors: " + known + ")";
            return result;
        }
        result.ok = true;
        result.endpoint = {x, y, floor, std::nullopt};
        result.label = "(" + formatNumber(x, 2) + ", " + formatNumber(y, 2) + ") on " + floorText(floors, floor);
        return result;
    }
    if (fields.size() > 1 && (parseNumber(fields[0], x) || (fields.size() == 3 && parseNumber(fields[1], y)))) {
        result.message = "'" + std::string(text) + "' is not X,Y,FLOOR (three fields, numbers for X and Y) nor a place name";
        return result;
    }
    const std::string wanted = lower(text);
    std::vector<const BundlePlace*> exact, partial;
    for (const BundlePlace& place : places) {
        if (lower(place.name) == wanted || lower(place.id) == wanted) exact.push_back(&place);
        else if (!place.name.empty() && lower(place.name).find(wanted) != std::string::npos) partial.push_back(&place);
    }
    const std::vector<const BundlePlace*>& found = !exact.empty() ? exact : partial;
    if (found.empty()) {
        result.message = "no room or point of interest is called '" + std::string(text) + "'";
        return result;
    }
    if (found.size() > 1) {
        result.message = "'" + std::string(text) + "' is ambiguous:";
        for (std::size_t i = 0; i < found.size() && i < 8; ++i)
            result.message += (i ? ", " : " ") + found[i]->name + " (" + found[i]->id + ", " + floorText(floors, found[i]->floor) + ")";
        if (found.size() > 8) result.message += " and " + std::to_string(found.size() - 8) + " more";
        result.message += "; give the id";
        return result;
    }
    const BundlePlace& place = *found.front();
    result.ok = true;
    result.place = &place;
    result.endpoint = {place.x, place.y, place.floor, std::nullopt};
    result.label = place.name.empty() ? place.id : place.name;
    return result;
}

}  // namespace libfloor::rt
