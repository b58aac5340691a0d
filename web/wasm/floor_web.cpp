// SPDX-License-Identifier: Apache-2.0
// The runtime for the browser (Emscripten, Embind): a bundle opened from bytes, its floors' plans
// for drawing, routes between two points, and the replay of a sensor log through the particle
// filter the way `floor-localize replay` runs it (same configuration, same scoring), update by
// update so that a Web Worker can hand each estimate and particle cloud to the page
// (docs/web-viewer.md). Results are JSON text; particles a Float32Array view.

#include <libfloor_rt/evaluation/track_evaluation.hpp>
#include <libfloor_rt/evaluation/truth_points.hpp>
#include <libfloor_rt/localizer/localizer.hpp>
#include <libfloor_rt/logs/sensor_log_file.hpp>
#include <libfloor_rt/map_bundle.hpp>
#include <libfloor_rt/number_format.hpp>
#include <libfloor_rt/routing/router.hpp>
#include <libfloor_rt/sensors/angles.hpp>

#include <emscripten/bind.h>
#include <emscripten/val.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace libfloor::rt::web {

namespace {

std::string jsonString(std::string_view text) {
    std::string out = "\"";
    for (const char c : text) {
        switch (c) {
            case '"': out += "\\\""; break;
            case '\\': out += "\\\\"; break;
            case '\n': out += "\\n"; break;
            case '\r': out += "\\r"; break;
            case '\t': out += "\\t"; break;
            default:
                if (static_cast<unsigned char>(c) < 0x20) {
                    char escaped[8];
                    std::snprintf(escaped, sizeof escaped, "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(c)));
                    out += escaped;
                } else {
                    out += c;
                }
        }
    }
    return out + "\"";
}

// Coordinates for drawing: millimetres are plenty, and the text stays short.
std::string num(double value) { return formatNumber(value, 3, TrailingZeros::Trim); }
std::string num(float value) { return num(static_cast<double>(value)); }

std::string pointList(const std::vector<std::pair<float, float>>& points) {
    std::string out = "[";
    for (std::size_t i = 0; i < points.size(); ++i) {
        if (i > 0) out += ',';
        out += num(points[i].first) + ',' + num(points[i].second);
    }
    return out + "]";
}

}  // namespace

// A map bundle from the bytes of a .floorbundle file, checked and decoded as an app opens it.
class WebBundle {
public:
    explicit WebBundle(const std::string& bytes) {
        // The reader wants an 8-byte aligned buffer (bundle_reader.hpp).
        m_storage.resize((bytes.size() + 7) / 8);
        if (!bytes.empty()) std::memcpy(m_storage.data(), bytes.data(), bytes.size());
        const std::span<const std::byte> view(reinterpret_cast<const std::byte*>(m_storage.data()), bytes.size());
        if (const Status s = m_bundle.open(view); s != Status::Ok) {
            m_error = "the bundle: " + std::string(toString(s)) + ": " + m_bundle.detail();
            return;
        }
        m_map = localizerMapOf(m_bundle);
        if (const std::string problem = checkLocalizerMap(m_map); !problem.empty()) {
            m_error = "the bundle: the localizer cannot use this map: " + problem;
            return;
        }
        m_router = std::make_unique<Router>(Router::fromBundle(m_bundle));
    }

    bool ok() const { return m_error.empty(); }
    std::string error() const { return m_error; }
    const MapBundle& bundle() const { return m_bundle; }
    const LocalizerMap& map() const { return m_map; }

    // {"building_id", "building_name", "floors": [{index, id, name, elevation, height}], "bounds": [minX, minY, maxX, maxY]}
    std::string infoJson() const {
        const BundleMetadata& meta = m_bundle.metadata();
        std::string out = "{\"building_id\":" + jsonString(meta.buildingId) + ",\"building_name\":" + jsonString(meta.buildingName) +
                          ",\"floors\":[";
        for (std::size_t i = 0; i < meta.floors.size(); ++i) {
            const BundleFloor& f = meta.floors[i];
            if (i > 0) out += ',';
            out += "{\"index\":" + std::to_string(i) + ",\"id\":" + jsonString(f.id) + ",\"name\":" + jsonString(f.name) +
                   ",\"elevation\":" + num(f.elevation) + ",\"height\":" + num(f.height) + "}";
        }
        float minX = 0, minY = 0, maxX = 0, maxY = 0;
        bool any = false;
        const auto extend = [&](float x, float y) {
            if (!any) {
                minX = maxX = x;
                minY = maxY = y;
                any = true;
            }
            minX = std::min(minX, x), maxX = std::max(maxX, x), minY = std::min(minY, y), maxY = std::max(maxY, y);
        };
        for (const DisplayWall& w : m_bundle.display().walls) extend(w.x0, w.y0), extend(w.x1, w.y1);
        for (const DisplayPolygon& p : m_bundle.display().polygons)
            for (const auto& [x, y] : p.points) extend(x, y);
        for (std::size_t v = 0; v < m_bundle.navMesh().vertices.size(); ++v)
            extend(m_bundle.navMesh().vertices[v].x, m_bundle.navMesh().vertices[v].y);
        return out + "],\"bounds\":[" + num(minX) + ',' + num(minY) + ',' + num(maxX) + ',' + num(maxY) + "]}";
    }

    // One floor's plan: walls (x0,y0,x1,y1,thickness,kind), openings (x0,y0,x1,y1,door), polygons
    // (role, flat points), rooms (name, flat outline) and the navigation mesh's triangles on it
    // (flat x,y triples of corners).
    std::string planJson(int floor) const {
        const BundleDisplay& d = m_bundle.display();
        std::string out = "{\"floor\":" + std::to_string(floor) + ",\"walls\":[";
        bool first = true;
        for (const DisplayWall& w : d.walls) {
            if (w.floor != floor) continue;
            out += (first ? "[" : ",[") + num(w.x0) + ',' + num(w.y0) + ',' + num(w.x1) + ',' + num(w.y1) + ',' + num(w.thickness) + ',' +
                   std::to_string(w.kind) + ']';
            first = false;
        }
        out += "],\"openings\":[";
        first = true;
        for (const DisplayOpening& o : d.openings) {
            if (o.floor != floor) continue;
            out += (first ? "[" : ",[") + num(o.x0) + ',' + num(o.y0) + ',' + num(o.x1) + ',' + num(o.y1) + ',' + (o.isDoor ? "1" : "0") + ']';
            first = false;
        }
        out += "],\"polygons\":[";
        first = true;
        for (const DisplayPolygon& p : d.polygons) {
            if (p.floor != floor) continue;
            out += std::string(first ? "" : ",") + "{\"role\":" + std::to_string(p.role) + ",\"points\":" + pointList(p.points) + "}";
            first = false;
        }
        out += "],\"rooms\":[";
        first = true;
        for (const BundlePlace& p : m_bundle.places()) {
            if (p.floor != floor || !p.isRoom) continue;
            out += std::string(first ? "" : ",") + "{\"id\":" + jsonString(p.id) + ",\"name\":" + jsonString(p.name) + ",\"x\":" + num(p.x) +
                   ",\"y\":" + num(p.y) + ",\"outline\":" + pointList(p.outline) + "}";
            first = false;
        }
        out += "],\"mesh\":[";
        first = true;
        const NavMeshView& mesh = m_bundle.navMesh();
        for (const NavTriangle& t : mesh.triangles) {
            if (t.floor != floor) continue;
            for (int k = 0; k < 3; ++k) {
                const NavVertex& v = mesh.vertices[t.v[k]];
                out += (first ? "" : ",") + num(v.x) + ',' + num(v.y);
                first = false;
            }
        }
        return out + "]}";
    }

    // {"status", "message", "length_m", "time_s", "points": [[x, y, z, floor], ...]}
    std::string routeJson(double x0, double y0, int floor0, double x1, double y1, int floor1) const {
        if (!m_router) return "{\"status\":\"bad-query\",\"message\":" + jsonString(m_error) + ",\"points\":[]}";
        RouteQuery query;
        query.from = {x0, y0, floor0, std::nullopt};
        query.to = {x1, y1, floor1, std::nullopt};
        const RouteResult r = m_router->route(query);
        std::string out = "{\"status\":" + jsonString(toString(r.status)) + ",\"message\":" + jsonString(r.message) +
                          ",\"length_m\":" + formatNumber(r.length, 2) + ",\"time_s\":" + formatNumber(r.time, 1) + ",\"points\":[";
        for (std::size_t i = 0; i < r.points.size(); ++i) {
            const RoutePoint& p = r.points[i];
            out += (i > 0 ? ",[" : "[") + num(p.x) + ',' + num(p.y) + ',' + num(p.z) + ',' + std::to_string(p.floor) + ']';
        }
        return out + "]}";
    }

private:
    std::vector<std::uint64_t> m_storage;
    MapBundle m_bundle;
    LocalizerMap m_map;
    std::unique_ptr<Router> m_router;
    std::string m_error;
};

// A sensor log replayed through the particle filter with floor-localize replay's defaults
// (5000 particles unless told, one thread, cluster estimator, mesh transition, Wi-Fi re-seed
// share 0.02, unknown start), one filter update per step(). The Bundle must outlive it (the
// worker deletes a Replay before it opens another bundle).
class WebReplay {
public:
    WebReplay(const WebBundle& bundle, const std::string& logBytes, double seed, int particles) : m_bundle(bundle) {
        if (!bundle.ok()) {
            m_error = bundle.error();
            return;
        }
        if (!(seed >= 0.0 && seed <= 9007199254740992.0) || seed != static_cast<double>(static_cast<std::uint64_t>(seed))) {
            m_error = "seed: a whole number from 0 to 2^53 (JavaScript numbers are exact up to there)";
            return;
        }
        if (particles < 1 || particles > 1000000) {
            m_error = "particles: from 1 to 1000000, got " + std::to_string(particles);
            return;
        }
        // The log's readers work on files, as the native tool's do: the bytes go to Emscripten's
        // in-memory file system first.
        const std::string path = "/replay-input.log";
        {
            std::ofstream file(path, std::ios::binary | std::ios::trunc);
            file.write(logBytes.data(), static_cast<std::streamsize>(logBytes.size()));
            if (!file) {
                m_error = "the log: cannot be stored in memory";
                return;
            }
        }
        m_format = detectLogFormatOfFile(path).value_or(LogFormat::Native);
        m_read = readSensorLogFile(path);
        if (!m_read.ok()) {
            // The reader names the file, here the in-memory one: the page knows the real name.
            std::string why = m_read.error;
            if (why.rfind(path + ": ", 0) == 0) why.erase(0, path.size() + 2);
            m_error = "the log: " + why;
            return;
        }
        LocalizerConfig config;
        config.seed = static_cast<std::uint64_t>(seed);
        config.particleCount = static_cast<std::size_t>(particles);
        config.threads = 1;
        config.wifiReseedShare = 0.02;  // floor-localize replay --wifi-reseed default
        m_localizer = std::make_unique<Localizer>(bundle.map(), config);
        if (m_localizer->status() != Status::Ok) {
            m_error = "the bundle: " + m_localizer->detail();
            m_localizer.reset();
        }
    }

    bool ok() const { return m_error.empty(); }
    std::string error() const { return m_error; }
    int eventCount() const { return static_cast<int>(m_read.log.events.size()); }
    int eventsRead() const { return static_cast<int>(m_next); }
    int updates() const { return static_cast<int>(m_track.size()); }

    // Pushes events up to and including the next one that makes a filter update; false when the
    // log ends first.
    bool step() {
        if (!m_localizer) return false;
        while (m_next < m_read.log.events.size()) {
            if (!m_localizer->push(m_read.log.events[m_next++])) continue;
            const PositionEstimate& e = m_localizer->estimate();
            const UpdateReport& report = m_localizer->lastReport();
            m_track.push_back({e.tMs, e.x, e.y, e.floor, report.lost, e.fixed});
            m_lostUpdates += report.lost;
            return true;
        }
        return false;
    }

    // The estimate after the latest update: {"update", "t_ms", "x", "y", "z", "floor", "heading_deg",
    // "sigma_m", "floor_probability", "lost", "fixed"}.
    std::string estimateJson() const {
        if (!m_localizer || m_track.empty()) return "null";
        const PositionEstimate& e = m_localizer->estimate();
        return "{\"update\":" + std::to_string(m_track.size()) + ",\"t_ms\":" + std::to_string(e.tMs) + ",\"x\":" + num(e.x) +
               ",\"y\":" + num(e.y) + ",\"z\":" + num(e.z) + ",\"floor\":" + std::to_string(e.floor) +
               ",\"heading_deg\":" + formatNumber(e.heading * kRadToDeg, 1) + ",\"sigma_m\":" + num(e.sigmaM) +
               ",\"floor_probability\":" + formatNumber(e.floorProbability, 3) + ",\"lost\":" + (e.lost ? "true" : "false") +
               ",\"fixed\":" + (e.fixed ? "true" : "false") + "}";
    }

    // The particles after the latest update, at most `maxCount` of them (evenly spaced through the
    // set), as x, y, floor, weight × count quadruples: a view into the module's memory, valid
    // until the next call (copy it with slice()).
    emscripten::val particles(int maxCount) {
        m_particleBuffer.clear();
        if (m_localizer && maxCount > 0) {
            const std::span<const Particle> all = m_localizer->particles();
            const std::size_t n = std::min(all.size(), static_cast<std::size_t>(maxCount));
            for (std::size_t i = 0; i < n; ++i) {
                const Particle& p = all[i * all.size() / n];
                m_particleBuffer.insert(m_particleBuffer.end(), {static_cast<float>(p.x), static_cast<float>(p.y),
                                                                 static_cast<float>(p.floor), static_cast<float>(p.weight)});
            }
        }
        return emscripten::val(emscripten::typed_memory_view(m_particleBuffer.size(), m_particleBuffer.data()));
    }

    // The log's ground truth in the plan frame: [[t_ms, x, y, floor or -1], ...].
    std::string truthJson() const {
        std::string out = "[";
        const TruthPoints truth = truthOf();
        for (std::size_t i = 0; i < truth.points.size(); ++i) {
            const TruthPoint& p = truth.points[i];
            out += (i > 0 ? ",[" : "[") + std::to_string(p.tMs) + ',' + num(p.x) + ',' + num(p.y) + ',' +
                   std::to_string(p.floor.value_or(-1)) + ']';
        }
        return out + "]";
    }

    // The figures `floor-localize replay --json` prints for the track so far, with its names and
    // decimals: {"updates", "lost_updates", "ground_truth": null or {"points", "points_before_fix", "median_m", "p75_m",
    // "p90_m", "mean_m", "max_m", "floor_hit_rate", "lost_share"}}.
    std::string evaluationJson() const {
        const TrackEvaluation ev = evaluateTrack(m_track, truthOf().points);
        std::string out = "{\"format\":" + jsonString(toString(m_format)) + ",\"events\":" + std::to_string(m_read.log.events.size()) +
                          ",\"updates\":" + std::to_string(m_track.size()) + ",\"lost_updates\":" + std::to_string(m_lostUpdates) +
                          ",\"ground_truth\":";
        if (ev.points.empty()) return out + "null}";
        return out + "{\"points\":" + std::to_string(ev.points.size()) + ",\"points_before_fix\":" +
               std::to_string(ev.pointsBeforeFix) + ",\"median_m\":" + formatNumber(ev.medianM, 3) +
               ",\"p75_m\":" + formatNumber(ev.p75M, 3) + ",\"p90_m\":" + formatNumber(ev.p90M, 3) + ",\"mean_m\":" +
               formatNumber(ev.meanM, 3) + ",\"max_m\":" + formatNumber(ev.maxM, 3) + ",\"floor_hit_rate\":" +
               formatNumber(ev.floorHitRate, 4) + ",\"lost_share\":" + formatNumber(ev.lostShare, 4) + "}}";
    }

private:
    TruthPoints truthOf() const {
        const MapBundle& b = m_bundle.bundle();
        return truthPointsOf(groundTruthOf(m_read.log), truthFloorIndices(b.metadata(), truthFloorNumberingOf(m_format)),
                             m_bundle.map().geo);
    }

    const WebBundle& m_bundle;
    LogFormat m_format = LogFormat::Native;
    LogReadResult m_read;
    std::unique_ptr<Localizer> m_localizer;
    std::size_t m_next = 0;
    std::vector<TrackPoint> m_track;
    std::size_t m_lostUpdates = 0;
    std::vector<float> m_particleBuffer;
    std::string m_error;
};

EMSCRIPTEN_BINDINGS(floor_web) {
    emscripten::class_<WebBundle>("Bundle")
        .constructor<const std::string&>()
        .function("ok", &WebBundle::ok)
        .function("error", &WebBundle::error)
        .function("infoJson", &WebBundle::infoJson)
        .function("planJson", &WebBundle::planJson)
        .function("routeJson", &WebBundle::routeJson);
    emscripten::class_<WebReplay>("Replay")
        .constructor<const WebBundle&, const std::string&, double, int>()
        .function("ok", &WebReplay::ok)
        .function("error", &WebReplay::error)
        .function("eventCount", &WebReplay::eventCount)
        .function("eventsRead", &WebReplay::eventsRead)
        .function("updates", &WebReplay::updates)
        .function("step", &WebReplay::step)
        .function("estimateJson", &WebReplay::estimateJson)
        .function("particles", &WebReplay::particles)
        .function("truthJson", &WebReplay::truthJson)
        .function("evaluationJson", &WebReplay::evaluationJson);
}

}  // namespace libfloor::rt::web
