// SPDX-License-Identifier: GPL-3.0-or-later
#include "dxf_layers.hpp"

namespace libfloor::dxf {

std::optional<geojson::FeatureMapping> readLayerMapping(const std::string& path, geojson::ImportLog& log) {
    const std::optional<nlohmann::json> document = geojson::readJsonFile(path, path, log);
    if (!document) return std::nullopt;
    const auto fail = [&](const std::string& pointer, const std::string& message) {
        log.file(Severity::Error, "dxf-layers", path, pointer, message,
                 R"(a layers mapping is {"layers": {"A-WALL": "wall", "A-DOOR": "door", "A-AREA": "room", ...}})");
    };
    const auto layers = document->is_object() ? document->find("layers") : document->end();
    if (!document->is_object() || layers == document->end() || !layers->is_object()) {
        fail("/layers", "'layers' must be an object from DXF layer names to roles (" + geojson::roleNames() + ")");
        return std::nullopt;
    }
    geojson::FeatureMapping mapping;
    mapping.file = path;
    mapping.property = "layer";
    bool usable = true;
    for (const auto& [layer, role] : layers->items()) {
        const std::optional<geojson::FeatureRole> known =
            role.is_string() ? geojson::roleNamed(role.get<std::string>()) : std::nullopt;
        if (!known) {
            std::string escaped;
            for (const char c : layer) escaped += c == '~' ? std::string("~0") : c == '/' ? std::string("~1") : std::string(1, c);
            fail("/layers/" + escaped, "layer '" + layer + "' maps to " + role.dump() + ", which is not one of " + geojson::roleNames());
            usable = false;
            continue;
        }
        mapping.values.emplace(layer, *known);
    }
    for (const auto& [key, member] : document->items()) {
        if (key != "layers") {
            log.file(Severity::Warning, "dxf-layers-member", path, "/" + key, "member '" + key + "' is not read (only 'layers' is)");
        }
    }
    if (!usable) return std::nullopt;
    return mapping;
}

}  // namespace libfloor::dxf
