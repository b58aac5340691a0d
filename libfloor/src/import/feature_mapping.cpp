// SPDX-License-Identifier: GPL-3.0-or-later
#include "feature_mapping.hpp"

#include <array>
#include <utility>

namespace libfloor::geojson {

namespace {

using nlohmann::json;

constexpr std::array<std::pair<std::string_view, FeatureRole>, 10> kRoles{{
    {"wall", FeatureRole::Wall},
    {"door", FeatureRole::Door},
    {"window", FeatureRole::Window},
    {"room", FeatureRole::Room},
    {"corridor", FeatureRole::Corridor},
    {"stair", FeatureRole::Stair},
    {"elevator", FeatureRole::Elevator},
    {"furniture", FeatureRole::Furniture},
    {"outline", FeatureRole::Outline},
    {"ignore", FeatureRole::Ignore},
}};

std::string roleList() {
    std::string names;
    for (const auto& [name, role] : kRoles) names += (names.empty() ? "" : ", ") + std::string(name);
    return names;
}

// "/values/Wa" with '~' and '/' escaped as RFC 6901 says.
std::string pointerTo(const std::string& parent, const std::string& key) {
    std::string escaped;
    for (const char c : key) {
        if (c == '~') escaped += "~0";
        else if (c == '/') escaped += "~1";
        else escaped += c;
    }
    return parent + "/" + escaped;
}

}  // namespace

std::optional<FeatureRole> roleNamed(std::string_view name) {
    for (const auto& [n, role] : kRoles) {
        if (n == name) return role;
    }
    return std::nullopt;
}

std::string roleNames() { return roleList(); }

std::string_view roleName(FeatureRole role) {
    for (const auto& [name, r] : kRoles) {
        if (r == role) return name;
    }
    return "?";
}

std::optional<FeatureMapping> readFeatureMapping(const std::string& path, ImportLog& log) {
    const std::optional<json> document = readJsonFile(path, path, log);
    if (!document) return std::nullopt;
    const auto fail = [&](const std::string& pointer, const std::string& message) {
        log.file(Severity::Error, "geojson-mapping", path, pointer, message,
                 R"(a mapping is {"property": "type", "values": {"Wall": "wall", ...}, "stairs": {"lowerFloor": "F0", "upperFloor": "F1"}})");
    };
    if (!document->is_object()) {
        fail("", "the mapping must be a JSON object");
        return std::nullopt;
    }
    FeatureMapping mapping;
    mapping.file = path;
    bool usable = true;
    const auto property = document->find("property");
    if (property == document->end() || !property->is_string() || property->get<std::string>().empty()) {
        fail("/property", "'property' must name the feature property that says what a feature is (e.g. \"type\")");
        usable = false;
    } else {
        mapping.property = property->get<std::string>();
    }
    const auto values = document->find("values");
    if (values == document->end() || !values->is_object()) {
        fail("/values", "'values' must be an object from property values to roles (" + roleList() + ")");
        return std::nullopt;
    }
    for (const auto& item : values->items()) {
        // Named references, not a structured binding: clang before 16 cannot capture those in a lambda.
        const std::string& value = item.key();
        const auto& role = item.value();
        const std::string at = pointerTo("/values", value);
        const auto known = role.is_string() ? std::find_if(kRoles.begin(), kRoles.end(),
                                                           [&](const auto& r) { return r.first == role.get<std::string>(); })
                                            : kRoles.end();
        if (known == kRoles.end()) {
            fail(at, "value '" + value + "' maps to " + role.dump() + ", which is not one of " + roleList());
            usable = false;
            continue;
        }
        mapping.values.emplace(value, known->second);
    }
    if (const auto stairs = document->find("stairs"); stairs != document->end()) {
        for (const auto& [key, field] : {std::pair{"lowerFloor", &mapping.stairLowerFloor}, std::pair{"upperFloor", &mapping.stairUpperFloor}}) {
            if (!stairs->is_object() || !stairs->contains(key) || !(*stairs)[key].is_string()) {
                fail(std::string("/stairs/") + key, std::string("'stairs' needs '") + key + "', the id of a floor (\"F0\", \"F1\", ...)");
                usable = false;
                continue;
            }
            *field = (*stairs)[key].get<std::string>();
        }
    }
    if (!usable) return std::nullopt;
    return mapping;
}

}  // namespace libfloor::geojson
