// SPDX-License-Identifier: Apache-2.0
// The C ABI over Localizer: every entry point catches everything (allocation failures are the
// only exceptions the runtime can raise) and turns it into a status code.
#include <libfloor_rt/c_api/floor_localizer.h>

#include <libfloor_rt/localizer/localizer.hpp>
#include <libfloor_rt/map_bundle.hpp>
#include <libfloor_rt/routing/destination_field.hpp>
#include <libfloor_rt/routing/router.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <new>
#include <string>
#include <vector>

using namespace libfloor::rt;

struct floor_localizer {
    std::vector<std::byte> bytes;  // the bundle's bytes: MapBundle views them in place
    MapBundle bundle;
    LocalizerMap map;
    std::unique_ptr<Localizer> localizer;
    std::unique_ptr<Router> router;  // made at the first destination
    std::string error;
    std::vector<floor_estimate> smoothed;  // the last smoothed track, and after how many updates
    std::uint64_t smoothedAfterUpdates = 0;
    bool smoothedValid = false;
};

namespace {

template <typename F>
int guarded(floor_localizer* h, F&& body) noexcept {
    if (!h) return -FLOOR_ERROR_INVALID_ARGUMENT;
    try {
        h->error.clear();
        return body();
    } catch (const std::bad_alloc&) {
        h->error = "out of memory";
        return -FLOOR_ERROR_NO_MEMORY;
    } catch (...) {
        h->error = "internal error";
        return -FLOOR_ERROR_INTERNAL;
    }
}

SensorTime timeOf(int64_t tMs, int64_t sensorNs) {
    SensorTime t;
    t.tMs = tMs;
    if (sensorNs >= 0) t.sensorNs = sensorNs;
    return t;
}

int pushEvent(floor_localizer* h, const SensorEvent& event) {
    const std::int64_t tMs = timeOf(event).tMs;
    if (tMs < -kMaxEventTimeMs || tMs > kMaxEventTimeMs) {
        h->error = "event: t_ms " + std::to_string(tMs) + " is more than 1e15 ms (about 31 700 years) from 0";
        return -FLOOR_ERROR_INVALID_ARGUMENT;
    }
    return h->localizer->push(event) ? 1 : 0;
}

bool finite3(double x, double y, double z) { return std::isfinite(x) && std::isfinite(y) && std::isfinite(z); }

floor_estimate toC(const PositionEstimate& e) {
    floor_estimate out{};
    out.valid = e.valid ? 1 : 0;
    out.t_ms = e.tMs;
    out.x = e.x;
    out.y = e.y;
    out.z = e.z;
    out.floor = e.floor;
    out.heading_rad = e.heading;
    out.sigma_m = e.sigmaM;
    out.floor_probability = e.floorProbability;
    out.lost = e.lost ? 1 : 0;
    out.fixed = e.fixed ? 1 : 0;
    return out;
}

}  // namespace

extern "C" {

void floor_localizer_default_options(floor_localizer_options* options) {
    if (!options) return;
    *options = {};
    options->particle_count = 5000;
    options->seed = 1;
    options->threads = 1;
    options->smoothing_particles = 1000;
}

int floor_localizer_create(const uint8_t* bundle, size_t size, const floor_localizer_options* options, floor_localizer** out) {
    if (!out) return FLOOR_ERROR_INVALID_ARGUMENT;
    *out = nullptr;
    if (!bundle || size == 0) return FLOOR_ERROR_INVALID_ARGUMENT;
    try {
        auto h = std::make_unique<floor_localizer>();
        // 8-byte aligned copy: the bundle's arrays are viewed in place.
        h->bytes.resize(size);
        std::memcpy(h->bytes.data(), bundle, size);
        if (h->bundle.open(h->bytes) != Status::Ok) return FLOOR_ERROR_BAD_BUNDLE;
        h->map = localizerMapOf(h->bundle);
        LocalizerConfig config;
        floor_localizer_options o;
        floor_localizer_default_options(&o);
        if (options) o = *options;
        config.particleCount = o.particle_count == 0 ? 5000 : o.particle_count;
        config.seed = o.seed;
        config.threads = o.threads;
        config.estimator = o.estimator == 1 ? EstimatorKind::WeightedMean : EstimatorKind::BestCluster;
        config.transition = o.transition == 1 ? TransitionModel::GridRandomWalk : TransitionModel::Mesh;
        config.recordForSmoothing = o.record_for_smoothing != 0;
        if (o.smoothing_particles != 0) config.smoothingParticles = o.smoothing_particles;
        // Options the localizer rejects whatever the bundle (smoothing needs the mesh transition).
        if (config.recordForSmoothing && config.transition != TransitionModel::Mesh) return FLOOR_ERROR_INVALID_ARGUMENT;
        h->localizer = std::make_unique<Localizer>(h->map, config);
        if (h->localizer->status() != Status::Ok) return FLOOR_ERROR_BAD_BUNDLE;
        *out = h.release();
        return FLOOR_OK;
    } catch (const std::bad_alloc&) {
        return FLOOR_ERROR_NO_MEMORY;
    } catch (...) {
        return FLOOR_ERROR_INTERNAL;
    }
}

void floor_localizer_destroy(floor_localizer* localizer) { delete localizer; }

const char* floor_localizer_last_error(const floor_localizer* localizer) { return localizer ? localizer->error.c_str() : ""; }

int floor_localizer_start_at(floor_localizer* h, double x, double y, int32_t floor, int32_t hasHeading, double headingRad,
                             double radiusM) {
    const int r = guarded(h, [&] {
        if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(radiusM) || (hasHeading && !std::isfinite(headingRad))) {
            h->error = "start: coordinates, heading and radius must be finite numbers";
            return -FLOOR_ERROR_INVALID_ARGUMENT;
        }
        const std::optional<double> heading = hasHeading ? std::optional<double>(headingRad) : std::nullopt;
        if (h->localizer->startAt(x, y, floor, heading, radiusM) != Status::Ok) {
            h->error = h->localizer->detail();
            return -FLOOR_ERROR_INVALID_ARGUMENT;
        }
        return 0;
    });
    return r < 0 ? -r : r;
}

int floor_localizer_push_accelerometer(floor_localizer* h, int64_t tMs, int64_t sensorNs, double x, double y, double z) {
    return guarded(h, [&] {
        if (!finite3(x, y, z)) return 0;  // a broken sample is dropped, as the sensor pipeline would
        return pushEvent(h, AccelerometerEvent{timeOf(tMs, sensorNs), {x, y, z}});
    });
}

int floor_localizer_push_gyroscope(floor_localizer* h, int64_t tMs, int64_t sensorNs, double x, double y, double z) {
    return guarded(h, [&] {
        if (!finite3(x, y, z)) return 0;
        return pushEvent(h, GyroscopeEvent{timeOf(tMs, sensorNs), {x, y, z}});
    });
}

int floor_localizer_push_magnetometer(floor_localizer* h, int64_t tMs, int64_t sensorNs, double x, double y, double z) {
    return guarded(h, [&] {
        if (!finite3(x, y, z)) return 0;
        return pushEvent(h, MagnetometerEvent{timeOf(tMs, sensorNs), {x, y, z}});
    });
}

int floor_localizer_push_pressure(floor_localizer* h, int64_t tMs, int64_t sensorNs, double hpa) {
    return guarded(h, [&] { return pushEvent(h, BarometerEvent{timeOf(tMs, sensorNs), hpa}); });
}

int floor_localizer_push_wifi_scan(floor_localizer* h, int64_t tMs, const char* const* bssids, const int32_t* rssi, size_t count) {
    return guarded(h, [&] {
        if (count > 0 && (!bssids || !rssi)) {
            h->error = "wifi scan: bssids and rssi must not be NULL when count > 0";
            return -FLOOR_ERROR_INVALID_ARGUMENT;
        }
        WifiScanEvent scan;
        scan.time.tMs = tMs;
        for (size_t i = 0; i < count; ++i) {
            if (!bssids[i]) continue;
            WifiReading r;
            r.bssid = bssids[i];
            r.rssi = rssi[i];
            scan.readings.push_back(std::move(r));
        }
        return pushEvent(h, scan);
    });
}

int floor_localizer_push_ble(floor_localizer* h, int64_t tMs, const char* uuid, int32_t major, int32_t minor, const char* mac,
                             int32_t rssi) {
    return guarded(h, [&] {
        BleBeaconEvent e;
        e.time.tMs = tMs;
        if (uuid) e.uuid = uuid;
        if (mac) e.mac = mac;
        e.major = major;
        e.minor = minor;
        e.rssi = rssi;
        return pushEvent(h, e);
    });
}

int floor_localizer_push_gps(floor_localizer* h, int64_t tMs, double latitudeDeg, double longitudeDeg, double accuracyM) {
    return guarded(h, [&] {
        GpsFixEvent e;
        e.time.tMs = tMs;
        e.latitudeDeg = latitudeDeg;
        e.longitudeDeg = longitudeDeg;
        e.accuracyM = accuracyM;
        return pushEvent(h, e);
    });
}

int floor_localizer_get_estimate(const floor_localizer* h, floor_estimate* out) {
    if (!h || !out) return FLOOR_ERROR_INVALID_ARGUMENT;
    *out = toC(h->localizer->estimate());
    return FLOOR_OK;
}

size_t floor_localizer_particle_count(const floor_localizer* h) { return h ? h->localizer->particles().size() : 0; }

size_t floor_localizer_get_particles(const floor_localizer* h, floor_particle* out, size_t capacity) {
    if (!h || !out) return 0;
    const auto particles = h->localizer->particles();
    const size_t n = std::min(capacity, particles.size());
    for (size_t i = 0; i < n; ++i) {
        const Particle& p = particles[i];
        out[i] = {p.x, p.y, p.z, p.heading, p.weight, p.floor};
    }
    return n;
}

int floor_localizer_smooth_track(floor_localizer* h, floor_estimate* out, size_t capacity, size_t* count) {
    const int r = guarded(h, [&] {
        if (!count || (!out && capacity > 0)) {
            h->error = "smooth track: count must not be NULL, nor out when capacity > 0";
            return -FLOOR_ERROR_INVALID_ARGUMENT;
        }
        *count = 0;
        if (!h->localizer->config().recordForSmoothing) {
            h->error = "smooth track: the localizer was created without record_for_smoothing";
            return -FLOOR_ERROR_INVALID_ARGUMENT;
        }
        if (!h->smoothedValid || h->smoothedAfterUpdates != h->localizer->updateCount()) {
            const SmoothedTrack track = h->localizer->smoothTrack();
            h->smoothed.clear();
            for (const SmoothedEstimate& s : track.estimates) h->smoothed.push_back(toC(s.estimate));
            h->smoothedAfterUpdates = h->localizer->updateCount();
            h->smoothedValid = true;
        }
        *count = h->smoothed.size();
        std::copy_n(h->smoothed.begin(), std::min(capacity, h->smoothed.size()), out);
        return 0;
    });
    return r < 0 ? -r : r;
}

int floor_localizer_set_destination_field(floor_localizer* h, const float* distance, size_t count) {
    const int r = guarded(h, [&] {
        if (count == 0 || !distance) {
            h->localizer->setDestinationField({});
            return 0;
        }
        if (count != h->map.mesh.vertices.size()) {
            h->error = "destination field: " + std::to_string(count) + " values for a mesh of " +
                       std::to_string(h->map.mesh.vertices.size()) + " vertices";
            return -FLOOR_ERROR_INVALID_ARGUMENT;
        }
        h->localizer->setDestinationField(std::vector<float>(distance, distance + count));
        return 0;
    });
    return r < 0 ? -r : r;
}

int floor_localizer_set_destination(floor_localizer* h, double x, double y, int32_t floor) {
    const int r = guarded(h, [&] {
        if (!std::isfinite(x) || !std::isfinite(y)) {
            h->error = "destination: coordinates must be finite numbers";
            return -FLOOR_ERROR_INVALID_ARGUMENT;
        }
        if (!h->router) h->router = std::make_unique<Router>(routingMapOf(h->bundle));
        RouteQuery query;
        query.to = {x, y, floor, std::nullopt};
        const DestinationField field = DestinationField::compute(*h->router, query);
        if (h->localizer->setDestination(field) != Status::Ok) {
            h->error = h->localizer->detail();
            return -FLOOR_ERROR_INVALID_ARGUMENT;
        }
        return 0;
    });
    return r < 0 ? -r : r;
}

int floor_localizer_clear_destination(floor_localizer* h) {
    const int r = guarded(h, [&] {
        h->localizer->clearDestination();
        return 0;
    });
    return r < 0 ? -r : r;
}

}  // extern "C"
