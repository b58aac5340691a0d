// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/wifi_model_text.hpp"

#include "core/element_properties.hpp"

#include <libfloor/model/enum_names.hpp>
#include <libfloor/wifi/model_kind.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <utility>

namespace libfloor::editor {
namespace {

std::string_view trimmed(std::string_view text) {
    while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
    while (!text.empty() && (text.back() == ' ' || text.back() == '\t')) text.remove_suffix(1);
    return text;
}

std::vector<std::string_view> pieces(std::string_view text, char separator) {
    std::vector<std::string_view> parts;
    std::size_t start = 0;
    while (true) {
        const std::size_t end = text.find(separator, start);
        parts.push_back(trimmed(text.substr(start, end == std::string_view::npos ? std::string_view::npos : end - start)));
        if (end == std::string_view::npos) return parts;
        start = end + 1;
    }
}

std::string readNumber(std::string_view text, double& out) {
    double value = 0.0;
    const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || ec != std::errc() || ptr != text.data() + text.size() || !std::isfinite(value))
        return "'" + std::string(text) + "' is not a finite number";
    out = value;
    return {};
}

// A wall material, "door", or a name the access point's models already carry (validation warns
// about those; refusing them here would block every other edit of the entry).
bool knownMaterial(std::string_view name, const std::vector<WifiModelParams>& current) {
    if (name == "door" || enumFromString<WallMaterial>(name)) return true;
    return std::any_of(current.begin(), current.end(),
                       [&](const WifiModelParams& m) { return m.wallAttenuation.count(std::string(name)) > 0; });
}

std::string materialNames() {
    std::string names;
    for (std::string_view name : enumNames<WallMaterial>()) names += std::string(name) + ", ";
    return names + "door";
}

std::string kindNames() {
    std::string names;
    for (WifiModelKind kind : allWifiModelKinds()) names += (names.empty() ? "" : ", ") + std::string(toString(kind));
    return names;
}

// One entry "kind: key=value, ..."; the hidden fields stay at their defaults here.
std::string parseEntry(std::string_view text, const std::vector<WifiModelParams>& current, WifiModelParams& out) {
    const std::size_t colon = text.find(':');
    const std::string_view kind = trimmed(text.substr(0, colon));
    if (kind.empty()) return "expected '<model kind>: p0=..., gamma=...', got '" + std::string(text) + "'";
    const bool inUse = std::any_of(current.begin(), current.end(), [&](const WifiModelParams& m) { return m.model == kind; });
    if (!wifiModelKindFromString(kind) && !inUse)
        return "'" + std::string(kind) + "' is not a model kind (" + kindNames() + ")";
    WifiModelParams entry;
    entry.model = std::string(kind);
    if (colon == std::string_view::npos) {
        out = std::move(entry);
        return {};
    }
    std::vector<std::string> seen;
    for (std::string_view pair : pieces(text.substr(colon + 1), ',')) {
        if (pair.empty()) continue;
        const std::size_t eq = pair.find('=');
        if (eq == std::string_view::npos) return "expected key=value, got '" + std::string(pair) + "'";
        const std::string key(trimmed(pair.substr(0, eq)));
        const std::string_view value = trimmed(pair.substr(eq + 1));
        if (std::find(seen.begin(), seen.end(), key) != seen.end()) return "'" + key + "' is given twice";
        seen.push_back(key);
        if (key == "region") {
            entry.region = std::string(value);
            continue;
        }
        double number = 0.0;
        if (std::string error = readNumber(value, number); !error.empty()) return key + ": " + error;
        if (key == "p0") entry.txPower = number;
        else if (key == "gamma") entry.exponent = number;
        else if (key == "floor") entry.floorAttenuation = number;
        else if (key.rfind("wall.", 0) == 0 && knownMaterial(std::string_view(key).substr(5), current))
            entry.wallAttenuation[key.substr(5)] = number;
        else if (key.rfind("wall.", 0) == 0)
            return "'" + key.substr(5) + "' is not a wall material (" + materialNames() + ")";
        else
            return "unknown key '" + key + "' (p0, gamma, floor, wall.<material>, region)";
    }
    out = std::move(entry);
    return {};
}

void keepHiddenFields(WifiModelParams& entry, const WifiModelParams& old) {
    entry.position = old.position;
    entry.floor = old.floor;
    entry.rmse = old.rmse;
    entry.observations = old.observations;
    entry.perFloorOffset = old.perFloorOffset;
}

}  // namespace

std::string formatWifiModels(const std::vector<WifiModelParams>& models) {
    std::string text;
    for (const WifiModelParams& m : models) {
        std::string entry = m.model + ": p0=" + formatNumber(m.txPower) + ", gamma=" + formatNumber(m.exponent);
        if (m.floorAttenuation != 0.0) entry += ", floor=" + formatNumber(m.floorAttenuation);
        for (const auto& [material, attenuation] : m.wallAttenuation)
            entry += ", wall." + material + "=" + formatNumber(attenuation);
        if (!m.region.empty()) entry += ", region=" + m.region;
        text += (text.empty() ? "" : "; ") + entry;
    }
    return text;
}

std::string parseWifiModels(std::string_view text, const std::vector<WifiModelParams>& current,
                            std::vector<WifiModelParams>& out) {
    std::vector<WifiModelParams> models;
    if (!trimmed(text).empty()) {
        for (std::string_view part : pieces(text, ';')) {
            WifiModelParams entry;
            if (std::string error = parseEntry(part, current, entry); !error.empty())
                return "entry " + std::to_string(models.size() + 1) + ": " + error;
            models.push_back(std::move(entry));
        }
    }
    if (models.size() == current.size()) {
        for (std::size_t i = 0; i < models.size(); ++i) keepHiddenFields(models[i], current[i]);
    } else {
        // The n-th entry of a kind and region takes the hidden fields of the n-th old one.
        std::map<std::pair<std::string, std::string>, std::size_t> used;
        for (WifiModelParams& entry : models) {
            std::size_t skip = used[{entry.model, entry.region}]++;
            for (const WifiModelParams& old : current) {
                if (old.model != entry.model || old.region != entry.region) continue;
                if (skip-- == 0) {
                    keepHiddenFields(entry, old);
                    break;
                }
            }
        }
    }
    out = std::move(models);
    return {};
}

}  // namespace libfloor::editor
