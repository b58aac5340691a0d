// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/simulation/radio_world.hpp>

#include <libfloor_rt/number_format.hpp>

#include <algorithm>
#include <cmath>
#include <utility>

namespace libfloor::rt {

namespace {

bool finiteNonNegative(double v) { return std::isfinite(v) && v >= 0.0; }

std::string checkPrior(const char* name, const NormalPrior& p) {
    if (!std::isfinite(p.mean)) return std::string(name) + " mean is not a finite number";
    if (!finiteNonNegative(p.sd)) return std::string(name) + " sd must be a finite number >= 0";
    return {};
}

// N(mean, sd²) clamped to mean ± clampSds · sd, then into [low, high].
double drawClamped(SimRandom& random, const NormalPrior& p, double clampSds, double low, double high) {
    const double sd = std::max(p.sd, 0.0);
    const double limit = std::max(clampSds, 0.0) * sd;
    const double v = std::clamp(p.mean + sd * random.normal(), p.mean - limit, p.mean + limit);
    return std::clamp(v, low, high);
}

constexpr double kNoBound = 1e300;

RadioTransmitter drawTransmitter(SimRandom& random, const RadioWorldOptions& o, NormalPrior txPower, double shadowingSd) {
    RadioTransmitter t;
    t.txPowerDbm = drawClamped(random, txPower, o.clampSds, -kNoBound, kNoBound);
    t.exponent = drawClamped(random, o.exponent, o.clampSds, o.minExponent, kNoBound);
    t.slabLossDb = drawClamped(random, o.slabLossDb, o.clampSds, -kNoBound, 0.0);
    for (std::size_t m = 0; m < kSimMaterialCount; ++m) t.wallLossDb[m] = drawClamped(random, o.wallLossDb[m], o.clampSds, -kNoBound, 0.0);
    t.shadowing = ShadowingField(std::max(shadowingSd, 0.0), o.shadowingCorrelationM, o.shadowingFeatures, random);
    return t;
}

std::string beaconKey(const SimBeacon& b) {
    return b.uuid + "/" + std::to_string(b.major) + "/" + std::to_string(b.minor) + "/" + b.mac;
}

std::string fixed(double v, int decimals) { return formatNumber(v, decimals); }

std::string normal(const NormalPrior& p, int decimals) { return "N(" + fixed(p.mean, decimals) + ", " + fixed(p.sd, decimals) + "^2)"; }

}  // namespace

std::string checkRadioWorldOptions(const RadioWorldOptions& o) {
    const std::pair<const char*, NormalPrior> priors[] = {{"P0", o.txPowerDbm}, {"exponent", o.exponent}, {"slab loss", o.slabLossDb}};
    for (const auto& [name, prior] : priors) {
        if (std::string e = checkPrior(name, prior); !e.empty()) return "radio world: " + e;
    }
    for (std::size_t m = 0; m < kSimMaterialCount; ++m) {
        const std::string name = "wall loss of material " + std::to_string(m);
        if (std::string e = checkPrior(name.c_str(), o.wallLossDb[m]); !e.empty()) return "radio world: " + e;
    }
    const struct {
        const char* name;
        double value;
    } sds[] = {{"clamp (sds)", o.clampSds},
               {"wall offset sd", o.wallOffsetSdDb},
               {"Wi-Fi shadowing sd", o.shadowingSdDb},
               {"BLE shadowing sd", o.bleShadowingSdDb},
               {"beacon tx power sd", o.beaconTxPowerSdDb},
               {"estimated position sd", o.estimatedPositionSdM},
               {"estimated height sd", o.estimatedHeightSdM}};
    for (const auto& s : sds)
        if (!finiteNonNegative(s.value)) return std::string("radio world: ") + s.name + " must be a finite number >= 0";
    if (!std::isfinite(o.minExponent) || o.minExponent <= 0.0) return "radio world: the minimum exponent must be a finite number > 0";
    if (!(std::isfinite(o.shadowingCorrelationM) && o.shadowingCorrelationM > 0.0))
        return "radio world: the shadowing correlation length must be a finite number > 0 m";
    if (o.shadowingFeatures == 0 || o.shadowingFeatures > 65536) return "radio world: shadowing features must be 1 to 65536";
    return {};
}

double RadioWorld::meanRssiDbm(const RadioTransmitter& t, double x, double y, double z) const {
    const double d = std::sqrt((t.x - x) * (t.x - x) + (t.y - y) * (t.y - y) + (t.z - z) * (t.z - z));
    return logDistanceDbm(t.txPowerDbm, t.exponent, d) + walls.attenuationDb(x, y, z, t.x, t.y, t.z, t.wallLossDb) +
           t.slabLossDb * slabs.crossed(x, y, z, t.x, t.y, t.z) + t.shadowing.at(x, y, z);
}

RadioWorld drawRadioWorld(const SimulationScene& scene, const RadioWorldOptions& options, std::uint64_t seed) {
    RadioWorld world;
    world.seed = seed;
    SimRandom wallRandom(seed, "radio-world/walls");
    world.walls = WallObstacles(scene, std::max(options.wallOffsetSdDb, 0.0), wallRandom);
    world.slabs = FloorSlabs(scene);
    for (const SimAccessPoint& ap : scene.accessPoints) {
        SimRandom random(seed, "radio-world/ap/" + ap.id);
        RadioTransmitter t = drawTransmitter(random, options, options.txPowerDbm, options.shadowingSdDb);
        t.x = ap.x;
        t.y = ap.y;
        t.z = ap.z;
        if (ap.positionEstimated) {
            t.x += std::max(options.estimatedPositionSdM, 0.0) * random.normal();
            t.y += std::max(options.estimatedPositionSdM, 0.0) * random.normal();
            t.z += std::max(options.estimatedHeightSdM, 0.0) * random.normal();
            ++world.movedAccessPoints;
        }
        world.accessPoints.push_back(std::move(t));
    }
    for (const SimBeacon& b : scene.beacons) {
        SimRandom random(seed, "radio-world/beacon/" + beaconKey(b));
        RadioTransmitter t = drawTransmitter(random, options, {b.txPower, options.beaconTxPowerSdDb}, options.bleShadowingSdDb);
        t.x = b.x;
        t.y = b.y;
        t.z = b.z;
        world.beacons.push_back(std::move(t));
    }
    return world;
}

std::vector<std::string> describeRadioWorld(const RadioWorld& world, const RadioWorldOptions& o) {
    static constexpr const char* kMaterials[] = {"concrete", "brick", "drywall", "wood", "glass", "metallized glass", "metal", "unknown"};
    std::vector<std::string> lines;
    lines.push_back("radio world: seed " + std::to_string(world.seed) +
                    ", drawn by the simulator (docs/floor-localize.md), not the bundle's fitted models");
    lines.push_back("radio world: per AP P0 ~ " + normal(o.txPowerDbm, 1) + " dBm, exponent ~ " + normal(o.exponent, 2) + ", slab ~ " +
                    normal(o.slabLossDb, 1) + " dB, each clamped to mean +- " + fixed(o.clampSds, 1) + " sd (exponent >= " +
                    fixed(o.minExponent, 2) + ")");
    std::string walls = "radio world: per AP wall loss ~ N(mean, sd^2) dB by material:";
    for (std::size_t m = 0; m < kSimMaterialCount; ++m)
        walls += std::string(m == 0 ? " " : ", ") + kMaterials[m] + " (" + fixed(o.wallLossDb[m].mean, 1) + ", " +
                 fixed(o.wallLossDb[m].sd, 1) + ")";
    lines.push_back(walls + "; per wall offset sd " + fixed(o.wallOffsetSdDb, 1) + " dB");
    lines.push_back("radio world: shadowing per transmitter a Gaussian field, sd " + fixed(o.shadowingSdDb, 1) + " dB (Wi-Fi), " +
                    fixed(o.bleShadowingSdDb, 1) + " dB (BLE), correlation exp(-d / " + fixed(o.shadowingCorrelationM, 1) + " m), " +
                    std::to_string(o.shadowingFeatures) + " random Fourier features");
    lines.push_back("radio world: " + std::to_string(world.accessPoints.size() - world.movedAccessPoints) +
                    " APs at their known positions, " + std::to_string(world.movedAccessPoints) +
                    " at the bundle's estimated positions moved by N(0, " + fixed(o.estimatedPositionSdM, 1) + "^2) m horizontally, N(0, " +
                    fixed(o.estimatedHeightSdM, 1) + "^2) m vertically; " + std::to_string(world.beacons.size()) +
                    " beacons, P0 ~ N(advertised tx power, " + fixed(o.beaconTxPowerSdDb, 1) + "^2) dBm");
    return lines;
}

}  // namespace libfloor::rt
