// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Synthetic buildings and reference readings made from known model parameters, for the tests:
// the truth is known, so the fitting can be checked against it.

#include <libfloor/model/building.hpp>
#include <libfloor/wifi/propagation_model.hpp>
#include <libfloor/wifi/wifi_environment.hpp>

#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace libfloor::testing {

// Own mappings from the 64-bit engine (std distributions differ between standard libraries).
inline double uniform01(std::mt19937_64& rng) { return (static_cast<double>(rng() >> 11) + 0.5) * 0x1.0p-53; }
inline double uniform(std::mt19937_64& rng, double lo, double hi) { return lo + (hi - lo) * uniform01(rng); }
inline double gaussian(std::mt19937_64& rng) {  // Box–Muller
    const double u1 = uniform01(rng);
    const double u2 = uniform01(rng);
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
}

struct LayoutOptions {
    int floors = 1;
    double width = 30.0;
    double depth = 30.0;
    double floorHeight = 3.0;
    int wallsAcross = 0;  // interior walls parallel to y, evenly spaced along x
    int wallsAlong = 0;   // interior walls parallel to x, evenly spaced along y
    WallMaterial acrossMaterial = WallMaterial::Concrete;
    WallMaterial alongMaterial = WallMaterial::Drywall;
    bool outerGlass = false;  // outer walls of glass
};

inline Building makeLayout(const LayoutOptions& o) {
    Building b;
    b.id = "test-building";
    int wallId = 0;
    for (int f = 0; f < o.floors; ++f) {
        Floor floor;
        floor.id = "F" + std::to_string(f);
        floor.elevation = f * o.floorHeight;
        floor.height = o.floorHeight;
        FloorPolygon outline;
        outline.id = "outline-" + std::to_string(f);
        outline.points = {{0, 0}, {o.width, 0}, {o.width, o.depth}, {0, o.depth}};
        floor.polygons.push_back(outline);
        auto addWall = [&](Vec2 a, Vec2 c, WallMaterial m) {
            Wall w;
            w.id = "wall-" + std::to_string(wallId++);
            w.start = a;
            w.end = c;
            w.material = m;
            w.thickness = 0.2;
            floor.walls.push_back(w);
        };
        for (int i = 1; i <= o.wallsAcross; ++i) {
            const double x = o.width * i / (o.wallsAcross + 1);
            addWall({x, 0}, {x, o.depth}, o.acrossMaterial);
        }
        for (int i = 1; i <= o.wallsAlong; ++i) {
            const double y = o.depth * i / (o.wallsAlong + 1);
            addWall({0, y}, {o.width, y}, o.alongMaterial);
        }
        if (o.outerGlass) {
            addWall({0, 0}, {o.width, 0}, WallMaterial::Glass);
            addWall({o.width, 0}, {o.width, o.depth}, WallMaterial::Glass);
            addWall({o.width, o.depth}, {0, o.depth}, WallMaterial::Glass);
            addWall({0, o.depth}, {0, 0}, WallMaterial::Glass);
        }
        b.floors.push_back(std::move(floor));
    }
    return b;
}

// Adds an access point with one BSSID per virtual AP and returns its index.
inline std::size_t addAccessPoint(Building& b, const std::string& id, int virtualAps = 1) {
    AccessPoint ap;
    ap.id = id;
    for (int v = 0; v < virtualAps; ++v) {
        ap.bssids.push_back("02:00:00:00:" + std::string(id.size() > 1 ? id.substr(id.size() - 2) : id) + ":0" + std::to_string(v));
    }
    b.accessPoints.push_back(ap);
    return b.accessPoints.size() - 1;
}

struct TruthAp {
    std::size_t accessPoint = 0;  // index in building.accessPoints
    PropagationParams params;     // absolute position
    WifiModelTraits traits;
};

// `count` static references at random places of random floors, each with `scans` scans; every
// AP is read at every place (prediction + Gaussian noise of `noise` dB, each virtual AP with
// its own noise). Ids "ref-<n>" continuing after existing references.
inline void addReferences(Building& b, const std::vector<TruthAp>& truth, int count, int scans, double noise,
                          std::uint64_t seed, double phoneHeight = 1.2) {
    const WifiEnvironment env(b);
    std::mt19937_64 rng(seed);
    const std::size_t first = b.references.size();
    for (int i = 0; i < count; ++i) {
        ReferenceMeasurement ref;
        ref.id = "ref-" + std::to_string(first + static_cast<std::size_t>(i));
        const auto f = static_cast<std::size_t>(rng() % b.floors.size());
        ref.floor = b.floors[f].id;
        const Box3& box = env.bounds();
        ref.position = {uniform(rng, box.min.x + 0.5, box.max.x - 0.5), uniform(rng, box.min.y + 0.5, box.max.y - 0.5),
                        phoneHeight};
        const Vec3 absolute = env.toAbsolute(f, ref.position);
        for (int s = 0; s < scans; ++s) {
            WifiScan scan;
            scan.timeMs = 1000 * s;
            for (const TruthAp& t : truth) {
                const double mean = predictRssi(env, t.params, t.traits, absolute);
                for (const std::string& bssid : b.accessPoints[t.accessPoint].bssids) {
                    scan.readings.push_back({bssid, mean + noise * gaussian(rng), 2412});
                }
            }
            ref.scans.push_back(scan);
        }
        b.references.push_back(std::move(ref));
    }
}

}  // namespace libfloor::testing
