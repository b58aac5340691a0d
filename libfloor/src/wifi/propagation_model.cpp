// SPDX-License-Identifier: GPL-3.0-or-later
#include <libfloor/wifi/propagation_model.hpp>

#include <libfloor/model/ids.hpp>

#include <algorithm>
#include <cmath>

namespace libfloor {

PropagationParams empiricParams(Vec3 position) {
    PropagationParams p;
    p.position = position;
    p.txPower = -40.0;
    p.exponent = 3.0;
    p.slabAttenuation = -8.0;
    auto set = [&](WallMaterial m, double value) { p.wallAttenuation[obstacleClassOf(m)] = value; };
    set(WallMaterial::Concrete, -8.0);
    set(WallMaterial::Brick, -6.0);
    set(WallMaterial::Drywall, -1.0);
    set(WallMaterial::Wood, -3.0);
    set(WallMaterial::Glass, -4.0);
    set(WallMaterial::MetallizedGlass, -10.0);
    set(WallMaterial::Metal, -10.0);
    set(WallMaterial::Unknown, -3.0);
    p.wallAttenuation[kDoorObstacle] = -3.0;
    return p;
}

double predictRssi(const PropagationParams& params, double distance, const ObstacleCounts& counts) {
    double rssi = params.txPower - 10.0 * params.exponent * std::log10(std::max(distance, kMinimumDistance));
    rssi += params.slabAttenuation * counts.slabs;
    for (std::size_t c = 0; c < kObstacleClassCount; ++c) rssi += params.wallAttenuation[c] * counts.walls[c];
    return rssi;
}

double predictRssi(const WifiEnvironment& environment, const PropagationParams& params, const WifiModelTraits& traits,
                   Vec3 point) {
    ObstacleCounts counts;
    if (traits.slabs || traits.walls) counts = environment.countObstacles(params.position, point, traits.walls);
    if (!traits.slabs) counts.slabs = 0;
    return predictRssi(params, distance(params.position, point), counts);
}

const PropagationParams* AccessPointModel::paramsFor(std::size_t floor) const {
    if (floor < perFloor.size() && perFloor[floor]) return &*perFloor[floor];
    return everywhere ? &*everywhere : nullptr;
}

std::optional<double> predictRssi(const WifiEnvironment& environment, const AccessPointModel& model, std::size_t floor,
                                  Vec3 point) {
    const PropagationParams* params = model.paramsFor(floor);
    if (params == nullptr) return std::nullopt;
    return predictRssi(environment, *params, model.traits, point);
}

std::size_t storeyOf(const WifiEnvironment& environment, double z) {
    const auto& order = environment.floorsByElevation();
    if (order.empty()) return 0;
    std::size_t storey = order.front();
    for (std::size_t f : order) {
        if (environment.floorElevation(f) <= z) storey = f;
    }
    return storey;
}

std::optional<AccessPointModel> compileAccessPointModel(const WifiEnvironment& environment, const Building& building,
                                                        std::size_t accessPointIndex, WifiModelKind kind,
                                                        std::vector<Diagnostic>& diagnostics) {
    const AccessPoint& ap = building.accessPoints.at(accessPointIndex);
    // From the index: jsonPointerOf walks every element, once per access point a quadratic cost.
    const std::string apPointer = "/accessPoints/" + std::to_string(accessPointIndex);
    auto fail = [&](std::size_t entry, const std::string& message) {
        Diagnostic d;
        d.code = "wifi-model-unusable";
        d.elementId = ap.id;
        d.pointer = apPointer + "/models/" + std::to_string(entry);
        d.message = "access point '" + ap.id + "', model '" + std::string(toString(kind)) + "': " + message;
        diagnostics.push_back(std::move(d));
        return std::nullopt;
    };
    AccessPointModel model;
    model.accessPointId = ap.id;
    model.kind = kind;
    model.traits = traitsOf(kind);
    model.perFloor.resize(environment.floorCount());
    bool any = false;
    for (std::size_t i = 0; i < ap.models.size(); ++i) {
        const WifiModelParams& entry = ap.models[i];
        if (entry.model != toString(kind)) continue;
        const std::optional<Vec3> position = entry.position ? entry.position : ap.position;
        if (!position || !isFinite(*position)) return fail(i, "no finite position");
        const std::string& floorId = entry.floor.empty() ? ap.floor : entry.floor;
        const auto floor = environment.floorIndex(floorId);
        if (!floor) return fail(i, "unknown floor '" + floorId + "'");
        PropagationParams params;
        params.position = environment.toAbsolute(*floor, *position);
        params.txPower = entry.txPower;
        params.exponent = entry.exponent;
        if (!std::isfinite(params.txPower) || !std::isfinite(params.exponent)) return fail(i, "txPower/exponent not finite");
        if (model.traits.slabs) params.slabAttenuation = entry.floorAttenuation;
        if (model.traits.walls) {
            for (const auto& [name, value] : entry.wallAttenuation) {
                const auto cls = obstacleClassFromName(name);
                if (!cls) return fail(i, "unknown material '" + name + "' in wallAttenuation");
                params.wallAttenuation[*cls] = value;
            }
        }
        if (entry.region.empty()) {
            model.everywhere = params;
        } else {
            const auto region = environment.floorIndex(entry.region);
            if (!region) return fail(i, "unknown region floor '" + entry.region + "'");
            model.perFloor[*region] = params;
        }
        any = true;
    }
    if (!any) {
        Diagnostic d;
        d.code = "wifi-model-missing";
        d.elementId = ap.id;
        d.pointer = apPointer + "/models";
        d.message = "access point '" + ap.id + "' has no '" + std::string(toString(kind)) + "' model";
        diagnostics.push_back(std::move(d));
        return std::nullopt;
    }
    return model;
}

WifiModelParams toWifiModelParams(const WifiEnvironment& environment, const PropagationParams& params,
                                  WifiModelKind kind, const std::string& region) {
    const WifiModelTraits traits = traitsOf(kind);
    WifiModelParams out;
    out.model = std::string(toString(kind));
    const std::size_t floor = storeyOf(environment, params.position.z);
    out.floor = environment.floorId(floor);
    out.position = Vec3{params.position.x, params.position.y, params.position.z - environment.floorElevation(floor)};
    out.txPower = params.txPower;
    out.exponent = params.exponent;
    if (traits.slabs) out.floorAttenuation = params.slabAttenuation;
    if (traits.walls) {
        for (std::size_t c = 0; c < kObstacleClassCount; ++c) {
            out.wallAttenuation[std::string(obstacleClassName(c))] = params.wallAttenuation[c];
        }
    }
    out.region = region;
    return out;
}

}  // namespace libfloor
