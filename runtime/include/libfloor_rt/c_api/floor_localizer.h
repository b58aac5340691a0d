/* SPDX-License-Identifier: Apache-2.0 */
/* The localizer for Android (JNI) and iOS (Swift/Objective-C): a C ABI over
 * libfloor::rt::Localizer. An opaque handle, plain structs, status codes; no C++ exception ever
 * crosses it. The bundle bytes are copied, so the caller may free them after creation.
 * Not thread-safe per handle: call one handle from one thread at a time (the localizer itself
 * may use worker threads inside an update). docs/localizer.md describes the calls. */
#ifndef LIBFLOOR_RT_C_API_FLOOR_LOCALIZER_H
#define LIBFLOOR_RT_C_API_FLOOR_LOCALIZER_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct floor_localizer floor_localizer;

/* Status codes: 0 ok, otherwise what went wrong (floor_localizer_last_error says more). */
enum {
    FLOOR_OK = 0,
    FLOOR_ERROR_INVALID_ARGUMENT = 1, /* a null pointer, a value out of range, an unusable start */
    FLOOR_ERROR_BAD_BUNDLE = 2,       /* the bytes are not a readable map bundle */
    FLOOR_ERROR_NO_MEMORY = 3,
    FLOOR_ERROR_INTERNAL = 4
};

typedef struct floor_localizer_options {
    uint32_t particle_count; /* 0: 5000 */
    uint64_t seed;
    uint32_t threads;        /* 0: one per core, 1: the calling thread only */
    int32_t estimator;       /* 0 best cluster (default), 1 weighted mean */
    int32_t transition;      /* 0 navigation mesh (default), 1 random walks on the grid */
    int32_t record_for_smoothing; /* 1: keep every update's particles for floor_localizer_smooth_track
                                   * (32 bytes per kept particle per update); 0 (default): off */
    uint32_t smoothing_particles; /* particles kept per update for smoothing; 0: 1000 */
} floor_localizer_options;

typedef struct floor_estimate {
    int32_t valid;           /* 0 before the first update */
    int64_t t_ms;            /* the clock of the pushed events */
    double x, y, z;          /* building frame, metres; z absolute */
    int32_t floor;           /* index into the bundle's floor table */
    double heading_rad;      /* counter-clockwise from the plan's +x axis */
    double sigma_m;          /* horizontal spread of the particles */
    double floor_probability;
    int32_t lost;            /* the lost-track detector fired in the last update */
    int32_t fixed;           /* 0 while an unknown start has had no scan, beacon or GPS fix: a guess */
} floor_estimate;

typedef struct floor_particle {
    double x, y, z, heading_rad, weight;
    int32_t floor;
} floor_particle;

/* Fills `options` with the defaults. */
void floor_localizer_default_options(floor_localizer_options* options);

/* Opens a map bundle (copied) and creates a localizer; *out is NULL on failure. */
int floor_localizer_create(const uint8_t* bundle, size_t size, const floor_localizer_options* options, floor_localizer** out);
void floor_localizer_destroy(floor_localizer* localizer);

/* The message of the last failed call on this handle (empty when none); valid until the next call. */
const char* floor_localizer_last_error(const floor_localizer* localizer);

/* A known start; without it the start is uniform over every floor. radius_m 0: the point itself.
 * has_heading 0: heading unknown. */
int floor_localizer_start_at(floor_localizer* localizer, double x, double y, int32_t floor, int32_t has_heading,
                             double heading_rad, double radius_m);

/* Sensor events in time order. t_ms: one clock for all sensors; sensor_ns: the sensor's own
 * clock or -1. Each returns 1 when the event completed a filter update, 0 when not, or a
 * negative status. Android device frame, SI units (m/s², rad/s, µT, hPa, dBm). */
int floor_localizer_push_accelerometer(floor_localizer* localizer, int64_t t_ms, int64_t sensor_ns, double x, double y, double z);
int floor_localizer_push_gyroscope(floor_localizer* localizer, int64_t t_ms, int64_t sensor_ns, double x, double y, double z);
int floor_localizer_push_magnetometer(floor_localizer* localizer, int64_t t_ms, int64_t sensor_ns, double x, double y, double z);
int floor_localizer_push_pressure(floor_localizer* localizer, int64_t t_ms, int64_t sensor_ns, double hpa);
/* One Wi-Fi scan: `count` BSSIDs ("aa:bb:cc:dd:ee:ff") with their RSSI. */
int floor_localizer_push_wifi_scan(floor_localizer* localizer, int64_t t_ms, const char* const* bssids, const int32_t* rssi,
                                   size_t count);
/* A BLE beacon: uuid (may be NULL/empty) with major/minor, or only its mac. */
int floor_localizer_push_ble(floor_localizer* localizer, int64_t t_ms, const char* uuid, int32_t major, int32_t minor,
                             const char* mac, int32_t rssi);
int floor_localizer_push_gps(floor_localizer* localizer, int64_t t_ms, double latitude_deg, double longitude_deg,
                             double accuracy_m);

int floor_localizer_get_estimate(const floor_localizer* localizer, floor_estimate* out);
size_t floor_localizer_particle_count(const floor_localizer* localizer);
/* Copies up to `capacity` particles; returns how many were copied. */
size_t floor_localizer_get_particles(const floor_localizer* localizer, floor_particle* out, size_t capacity);

/* The whole track so far smoothed off-line (forward filtering, backward smoothing over every
 * update; docs/localizer.md "Off-line smoothing"): one estimate per update, oldest first. *count
 * is set to the number of updates; min(capacity, *count) are copied to `out` (which may be NULL
 * when capacity is 0, to ask for the count). The pass costs O(updates * smoothing_particles^2)
 * and runs once per number of updates: asking again before the next update copies its result.
 * INVALID_ARGUMENT when the handle was created without record_for_smoothing. */
int floor_localizer_smooth_track(floor_localizer* localizer, floor_estimate* out, size_t capacity, size_t* count);

/* Navigation prior: the distance to the destination at every vertex of the navigation mesh
 * (count must equal the mesh's vertex count), e.g. from the router's distance field; NULL/0 clears. */
int floor_localizer_set_destination_field(floor_localizer* localizer, const float* distance_at_vertex, size_t count);

/* Navigation prior towards a destination on the bundle's navigation mesh (the router's distance
 * field, default profile); INVALID_ARGUMENT when the point is off the mesh or unreachable. */
int floor_localizer_set_destination(floor_localizer* localizer, double x, double y, int32_t floor);
int floor_localizer_clear_destination(floor_localizer* localizer);

#ifdef __cplusplus
}
#endif

#endif
