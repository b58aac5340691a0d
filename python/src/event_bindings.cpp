// SPDX-License-Identifier: Apache-2.0
// Sensor events for Python: constructors for each kind an app pushes, and read_log() for every
// log format the runtime reads (native, ILC, IPIN; detected from the file when not given).

#include "bindings.hpp"
#include "read_log.hpp"

#include <libfloor_rt/logs/sensor_log_file.hpp>
#include <libfloor_rt/sensors/sensor_events.hpp>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <iterator>
#include <limits>
#include <stdexcept>
#include <optional>
#include <tuple>

namespace py = pybind11;

namespace libfloor::rt::python {

namespace {

struct LogError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

const char* kindOf(const SensorEvent& event) {
    static constexpr const char* kNames[] = {"accelerometer", "gyroscope", "magnetometer", "barometer", "wifi_scan",
                                             "ble_beacon",    "gps_fix",   "ground_truth", "rotation_vector"};
    static_assert(std::size(kNames) == std::variant_size_v<SensorEvent>);
    return kNames[event.index()];
}

SensorTime timeAt(std::int64_t tMs, std::optional<std::int64_t> sensorNs) { return {tMs, sensorNs}; }

template <typename Event>
PyEvent vectorEvent(std::int64_t tMs, double x, double y, double z, std::optional<std::int64_t> sensorNs) {
    Event e;
    e.time = timeAt(tMs, sensorNs);
    e.value = {x, y, z};
    return {e};
}

}  // namespace

void bindEvents(py::module_& m) {
    py::register_exception<LogError>(m, "LogError", PyExc_ValueError);

    py::class_<PyEvent>(m, "Event", "One timestamped sensor event (make one with accelerometer(), wifi_scan(), ...)")
        .def_property_readonly("t_ms", [](const PyEvent& e) { return timeOf(e.event).tMs; })
        .def_property_readonly("kind", [](const PyEvent& e) { return kindOf(e.event); })
        .def("__repr__", [](const PyEvent& e) {
            return "<libfloor_rt.Event " + std::string(kindOf(e.event)) + " at " + std::to_string(timeOf(e.event).tMs) + " ms>";
        });

    const auto vectorArgs = [](const char* unit) {
        return std::string("t_ms: the log's clock; x, y, z in ") + unit +
               " (Android device frame); sensor_ns: the sensor's own clock, when known";
    };
    m.def("accelerometer", &vectorEvent<AccelerometerEvent>, py::arg("t_ms"), py::arg("x"), py::arg("y"), py::arg("z"),
          py::arg("sensor_ns") = py::none(), vectorArgs("m/s^2").c_str());
    m.def("gyroscope", &vectorEvent<GyroscopeEvent>, py::arg("t_ms"), py::arg("x"), py::arg("y"), py::arg("z"),
          py::arg("sensor_ns") = py::none(), vectorArgs("rad/s").c_str());
    m.def("magnetometer", &vectorEvent<MagnetometerEvent>, py::arg("t_ms"), py::arg("x"), py::arg("y"), py::arg("z"),
          py::arg("sensor_ns") = py::none(), vectorArgs("uT").c_str());
    m.def("rotation_vector", &vectorEvent<RotationVectorEvent>, py::arg("t_ms"), py::arg("x"), py::arg("y"), py::arg("z"),
          py::arg("sensor_ns") = py::none(), "The vector part of Android's rotation vector");
    m.def(
        "barometer",
        [](std::int64_t tMs, double pressureHpa) -> PyEvent { return {BarometerEvent{{tMs, std::nullopt}, pressureHpa}}; },
        py::arg("t_ms"), py::arg("pressure_hpa"));
    m.def(
        "wifi_scan",
        [](std::int64_t tMs, const std::vector<std::tuple<std::string, int, int>>& readings) -> PyEvent {
            WifiScanEvent scan;
            scan.time = {tMs, std::nullopt};
            for (const auto& [bssid, rssi, frequency] : readings) scan.readings.push_back({bssid, rssi, frequency, std::nullopt});
            return {scan};
        },
        py::arg("t_ms"), py::arg("readings"), "readings: (bssid 'aa:bb:cc:dd:ee:ff', rssi dBm, frequency MHz) per access point heard");
    m.def(
        "ble_beacon",
        [](std::int64_t tMs, int rssi, const std::string& uuid, int major, int minor, const std::string& mac) -> PyEvent {
            BleBeaconEvent e;
            e.time = {tMs, std::nullopt};
            e.rssi = rssi;
            e.uuid = uuid;
            e.major = major;
            e.minor = minor;
            e.mac = mac;
            return {e};
        },
        py::arg("t_ms"), py::arg("rssi"), py::arg("uuid") = "", py::arg("major") = 0, py::arg("minor") = 0, py::arg("mac") = "");
    m.def(
        "gps_fix",
        [](std::int64_t tMs, double latitude, double longitude, double accuracyM, std::optional<double> altitude) -> PyEvent {
            GpsFixEvent e;
            e.time = {tMs, std::nullopt};
            e.latitudeDeg = latitude;
            e.longitudeDeg = longitude;
            e.accuracyM = accuracyM;
            e.altitudeM = altitude;
            return {e};
        },
        py::arg("t_ms"), py::arg("latitude"), py::arg("longitude"), py::arg("accuracy_m"), py::arg("altitude_m") = py::none());
    m.def(
        "ground_truth",
        [](std::int64_t tMs, double x, double y, std::optional<int> floor) -> PyEvent {
            GroundTruthEvent e;
            e.time = {tMs, std::nullopt};
            e.x = x;
            e.y = y;
            e.floor = floor;
            return {e};
        },
        py::arg("t_ms"), py::arg("x"), py::arg("y"), py::arg("floor") = py::none(),
        "Where the walker was (plan metres); the localizer ignores it, replay() scores against it");

    py::class_<ReadLog, std::shared_ptr<ReadLog>>(m, "Log", "A sensor log read by read_log(), events in time order")
        .def("__len__", [](const ReadLog& l) { return l.log.events.size(); })
        .def("__getitem__",
             [](const ReadLog& l, std::size_t i) {
                 if (i >= l.log.events.size()) throw py::index_error("event " + std::to_string(i) + " of " +
                                                                    std::to_string(l.log.events.size()));
                 return PyEvent{l.log.events[i]};
             })
        .def_property_readonly("format", [](const ReadLog& l) { return std::string(toString(l.format)); })
        .def_property_readonly("skipped_lines", [](const ReadLog& l) { return l.stats.skippedLines; })
        .def_property_readonly("truth",
                               [](const ReadLog& l) {
                                   const std::vector<GroundTruthEvent> truth = groundTruthOf(l.log);
                                   py::array_t<double> out({static_cast<py::ssize_t>(truth.size()), py::ssize_t{4}});
                                   auto view = out.mutable_unchecked<2>();
                                   for (std::size_t i = 0; i < truth.size(); ++i) {
                                       view(i, 0) = static_cast<double>(truth[i].time.tMs);
                                       view(i, 1) = truth[i].x;
                                       view(i, 2) = truth[i].y;
                                       view(i, 3) = truth[i].floor ? *truth[i].floor : std::numeric_limits<double>::quiet_NaN();
                                   }
                                   return out;
                               },
                               "Ground truth as the log gives it, n x 4: t_ms, x, y, floor (NaN: none); the floor is "
                               "the log's number (ILC: the floor name's), replay() maps it to bundle indices");

    m.def(
        "read_log",
        [](const std::string& path, std::optional<std::string> formatName) {
            std::optional<LogFormat> format;
            if (formatName) {
                format = logFormatFromName(*formatName);
                if (!format) throw LogError(path + ": unknown log format '" + *formatName + "' (native, ilc or ipin)");
            } else {
                format = detectLogFormatOfFile(path);
            }
            LogReadResult read = readSensorLogFile(path, format);
            if (!read.ok()) throw LogError(read.error);
            auto out = std::make_shared<ReadLog>();
            out->log = std::move(read.log);
            out->format = format.value_or(LogFormat::Native);
            out->stats = std::move(read.stats);
            return out;
        },
        py::arg("path"), py::arg("format") = py::none(),
        "Reads a sensor log: native, ilc or ipin (detected when not given). Damaged lines are skipped and counted "
        "(skipped_lines); a file that cannot be read or is no such log raises LogError");
}

}  // namespace libfloor::rt::python
