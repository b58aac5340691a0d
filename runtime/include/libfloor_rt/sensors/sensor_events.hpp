// SPDX-License-Identifier: Apache-2.0
#pragma once

// The sensor events the localizer is fed, whatever log or live source they came from. Every
// event carries the time of the log's own clock in milliseconds (one clock for all sensors of
// a log); inertial events may also carry the sensor's own clock in nanoseconds, whose
// differences are the accurate sampling intervals.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace libfloor::rt {

struct SensorTime {
    std::int64_t tMs = 0;                    // the log's clock
    std::optional<std::int64_t> sensorNs;    // the sensor's clock, when the source has one
};

// Android device frame: x right, y up the screen, z out of the screen (flat: a = (0, 0, 9.81)).
struct AccelerometerEvent {
    SensorTime time;
    std::array<double, 3> value{};  // m/s²
};

struct GyroscopeEvent {
    SensorTime time;
    std::array<double, 3> value{};  // rad/s, counter-clockwise positive about each axis
};

struct MagnetometerEvent {
    SensorTime time;
    std::array<double, 3> value{};  // µT
};

// Android's rotation vector (TYPE_ROTATION_VECTOR): the vector part (x, y, z) of the unit quaternion
// that turns the device frame into the earth frame (x east, y magnetic north, z up); the scalar
// part is sqrt(1 − x² − y² − z²). The phone's own fusion of gyroscope, accelerometer and compass.
struct RotationVectorEvent {
    SensorTime time;
    std::array<double, 3> value{};
};

struct BarometerEvent {
    SensorTime time;
    double pressureHpa = 0.0;
};

struct WifiReading {
    std::string bssid;  // lower case "aa:bb:cc:dd:ee:ff"
    int rssi = 0;       // dBm
    int frequencyMhz = 0;
    std::optional<std::int64_t> lastSeenMs;  // when the phone last heard it, same clock as tMs
};

// All readings of one scan.
struct WifiScanEvent {
    SensorTime time;
    std::vector<WifiReading> readings;
};

// An iBeacon (uuid/major/minor) or any beacon known only by its MAC.
struct BleBeaconEvent {
    SensorTime time;
    std::string uuid;  // lower case, empty when unknown
    int major = 0;
    int minor = 0;
    std::string mac;   // lower case, empty when unknown
    int rssi = 0;      // dBm
    std::optional<int> txPower;  // dBm at 1 m, as advertised
};

struct GpsFixEvent {
    SensorTime time;
    double latitudeDeg = 0.0;
    double longitudeDeg = 0.0;
    std::optional<double> altitudeM;
    double accuracyM = 0.0;  // the receiver's own horizontal error estimate
};

// Where the walker really was: metres of the floor's local frame, or WGS-84 degrees.
enum class GroundTruthFrame { LocalMetres, Wgs84 };

struct GroundTruthEvent {
    SensorTime time;
    GroundTruthFrame frame = GroundTruthFrame::LocalMetres;
    double x = 0.0;  // metres east, or longitude in degrees
    double y = 0.0;  // metres north, or latitude in degrees
    std::optional<int> floor;  // 0 = ground floor, negative below
};

using SensorEvent = std::variant<AccelerometerEvent, GyroscopeEvent, MagnetometerEvent,
                                 BarometerEvent, WifiScanEvent, BleBeaconEvent, GpsFixEvent,
                                 GroundTruthEvent, RotationVectorEvent>;

const SensorTime& timeOf(const SensorEvent& event) noexcept;

// A replayable recording: events in ascending tMs (ties keep their source order).
struct SensorEventLog {
    std::vector<SensorEvent> events;
};

// Stable sort by tMs: readers call it once after reading.
void sortByTime(SensorEventLog& log);

// The ground-truth events of a log, in time order.
std::vector<GroundTruthEvent> groundTruthOf(const SensorEventLog& log);

}  // namespace libfloor::rt
