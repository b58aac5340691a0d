// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/logs/ipin_log_reader.hpp>

#include "logs/log_text.hpp"

#include <libfloor_rt/sensors/mac_address.hpp>

#include <cmath>
#include <optional>

namespace libfloor::rt {

namespace {

using namespace logtext;

constexpr std::size_t kMaxFields = 16;
using LineFields = Fields<kMaxFields>;

std::string lowerCase(std::string_view text) {
    std::string s(text);
    for (char& c : s) c = static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
    return s;
}

struct Reader {
    LogReadResult& result;
    std::size_t line = 0;
    std::optional<WifiScanEvent> openScan;
    double openScanAppS = 0.0;
    std::int64_t previousT = 0;
    bool anyEvent = false;

    LogReadStats& stats() { return result.stats; }

    bool skip(LogSkipReason reason) {
        stats().skip(line, reason);
        return false;
    }
    bool count(const LineFields& f, std::size_t min, std::size_t max) {
        if (f.count < min) return skip(LogSkipReason::TooFewFields);
        if (f.count > max) return skip(LogSkipReason::TooManyFields);
        return true;
    }
    bool number(std::string_view text, double& out) {
        const NumberError e = parseDouble(text, out);
        return e == NumberError::None ? true : skip(toSkipReason(e));
    }
    bool integer(std::string_view text, int& out) {
        if (parseInt(text, out)) return true;
        double d = 0.0;  // "1.0" for a floor is fine, "1.5" is not
        const NumberError e = parseDouble(text, d);
        if (e == NumberError::None && d == std::floor(d) && std::abs(d) < 1e9) {
            out = static_cast<int>(d);
            return true;
        }
        return skip(e == NumberError::None ? LogSkipReason::BadValue : toSkipReason(e));
    }
    bool seconds(std::string_view text, double& s, std::int64_t& ms) {
        const NumberError e = parseDouble(text, s);
        if (e != NumberError::None || s < 0.0 || s > 1e10) return skip(LogSkipReason::BadTimestamp);
        ms = std::llround(s * 1000.0);
        return true;
    }
    bool sensorSeconds(std::string_view text, std::optional<std::int64_t>& ns) {
        double s = 0.0;
        const NumberError e = parseDouble(text, s);
        if (e != NumberError::None || s < 0.0 || s > 1e10) return skip(LogSkipReason::BadTimestamp);
        ns = std::llround(s * 1e9);
        return true;
    }

    void emit(SensorEvent event) {
        const std::int64_t t = timeOf(event).tMs;
        if (anyEvent && t < previousT) ++stats().outOfOrder;
        previousT = t;
        anyEvent = true;
        result.log.events.push_back(std::move(event));
        ++stats().events;
    }

    void flushScan() {
        if (!openScan) return;
        emit(std::move(*openScan));
        openScan.reset();
    }

    void vectorRecord(const LineFields& f, int kind) {
        if (!count(f, 6, 7)) return;  // accuracy is optional
        SensorTime t;
        double appS = 0.0;
        if (!seconds(f.at[1], appS, t.tMs) || !sensorSeconds(f.at[2], t.sensorNs)) return;
        std::array<double, 3> v{};
        for (std::size_t i = 0; i < 3; ++i) {
            if (!number(f.at[3 + i], v[i])) return;
        }
        if (kind == 0) emit(AccelerometerEvent{t, v});
        else if (kind == 1) emit(GyroscopeEvent{t, v});
        else emit(MagnetometerEvent{t, v});
    }

    // AHRS: pitch, roll, yaw in degrees, then the rotation vector's x, y, z (quaternion
    // components 2-4); only the rotation vector is kept, the angles are derived from it.
    void rotation(const LineFields& f) {
        if (!count(f, 9, 10)) return;  // accuracy is optional
        SensorTime t;
        double appS = 0.0;
        if (!seconds(f.at[1], appS, t.tMs) || !sensorSeconds(f.at[2], t.sensorNs)) return;
        std::array<double, 3> v{};
        for (std::size_t i = 0; i < 3; ++i) {
            if (!number(f.at[6 + i], v[i])) return;
        }
        if (v[0] * v[0] + v[1] * v[1] + v[2] * v[2] > 1.0 + 1e-6) {
            skip(LogSkipReason::BadValue);
            return;
        }
        emit(RotationVectorEvent{t, v});
    }

    void pressure(const LineFields& f) {
        if (!count(f, 4, 5)) return;
        BarometerEvent e;
        double appS = 0.0;
        if (!seconds(f.at[1], appS, e.time.tMs) || !sensorSeconds(f.at[2], e.time.sensorNs)) return;
        if (!number(f.at[3], e.pressureHpa)) return;
        if (!(e.pressureHpa > 100.0 && e.pressureHpa < 1200.0)) {
            skip(LogSkipReason::BadValue);
            return;
        }
        emit(e);
    }

    void wifi(const LineFields& f) {
        if (f.count < 7) {
            skip(LogSkipReason::TooFewFields);
            return;
        }
        // An SSID may itself contain ';': the last three fields are always BSSID, MHz, dBm.
        if (f.count > kMaxFields) {
            skip(LogSkipReason::TooManyFields);
            return;
        }
        double appS = 0.0;
        std::int64_t tMs = 0;
        if (!seconds(f.at[1], appS, tMs)) return;
        const std::string_view bssid = f.at[f.count - 3];
        WifiReading r;
        if (!parseMacAddress(bssid)) {
            skip(LogSkipReason::BadValue);
            return;
        }
        if (!integer(f.at[f.count - 2], r.frequencyMhz) || !integer(f.at[f.count - 1], r.rssi)) return;
        if (r.rssi >= 0 || r.rssi < -150 || r.frequencyMhz <= 0) {
            skip(LogSkipReason::BadValue);
            return;
        }
        r.bssid = lowerCase(bssid);
        if (openScan && appS != openScanAppS) flushScan();
        if (!openScan) {
            openScan = WifiScanEvent{SensorTime{tMs, std::nullopt}, {}};
            openScanAppS = appS;
        }
        openScan->readings.push_back(std::move(r));
    }

    void ble(const LineFields& f) {
        if (!count(f, 5, kMaxFields)) return;
        BleBeaconEvent e;
        double appS = 0.0;
        if (!seconds(f.at[1], appS, e.time.tMs)) return;
        const std::string_view kind = f.at[2];
        if (!parseMacAddress(f.at[3])) {
            skip(LogSkipReason::BadValue);
            return;
        }
        e.mac = lowerCase(f.at[3]);
        if (!integer(f.at[4], e.rssi)) return;
        if (kind == "iBeacon") {
            if (!count(f, 9, 9)) return;
            int tx = 0;
            if (!integer(f.at[5], tx) || !integer(f.at[6], e.major) || !integer(f.at[7], e.minor)) return;
            e.txPower = tx;
            e.uuid = lowerCase(f.at[8]);
        } else if (kind != "Eddystone") {
            skip(LogSkipReason::BadValue);
            return;
        }
        if (e.rssi >= 0 || e.rssi < -150) {
            skip(LogSkipReason::BadValue);
            return;
        }
        emit(e);
    }

    void gnss(const LineFields& f) {
        if (!count(f, 8, 11)) return;
        GpsFixEvent e;
        double appS = 0.0;
        if (!seconds(f.at[1], appS, e.time.tMs) || !sensorSeconds(f.at[2], e.time.sensorNs)) return;
        double alt = 0.0;
        if (!number(f.at[3], e.latitudeDeg) || !number(f.at[4], e.longitudeDeg) || !number(f.at[5], alt) ||
            !number(f.at[7], e.accuracyM))
            return;
        if (std::abs(e.latitudeDeg) > 90.0 || std::abs(e.longitudeDeg) > 180.0 || e.accuracyM < 0.0) {
            skip(LogSkipReason::BadValue);
            return;
        }
        e.altitudeM = alt;
        e.time.sensorNs.reset();  // GNSS time is not the inertial sensors' clock
        emit(e);
    }

    void position(const LineFields& f) {
        if (!count(f, 6, 7)) return;
        GroundTruthEvent e;
        e.frame = GroundTruthFrame::Wgs84;
        double appS = 0.0;
        if (!seconds(f.at[1], appS, e.time.tMs)) return;
        int floor = 0;
        if (!number(f.at[3], e.y) || !number(f.at[4], e.x) || !integer(f.at[5], floor)) return;
        if (std::abs(e.y) > 90.0 || std::abs(e.x) > 180.0) {
            skip(LogSkipReason::BadValue);
            return;
        }
        e.floor = floor;
        emit(e);
    }

    void onLine(std::size_t number, std::string_view text) {
        line = number;
        ++stats().totalLines;
        if (text.find_first_not_of(" \t") == std::string_view::npos) {
            ++stats().blankLines;
            return;
        }
        if (text.front() == '%') {
            ++stats().commentLines;
            return;
        }
        const LineFields f = split<kMaxFields>(text, ';', false);
        const std::string_view type = f.at[0];
        if (f.count < 2) {
            skip(LogSkipReason::TooFewFields);
            return;
        }
        if (type == "ACCE") vectorRecord(f, 0);
        else if (type == "GYRO") vectorRecord(f, 1);
        else if (type == "MAGN") vectorRecord(f, 2);
        else if (type == "AHRS") rotation(f);
        else if (type == "PRES") pressure(f);
        else if (type == "WIFI") wifi(f);
        else if (type == "BLE4") ble(f);
        else if (type == "GNSS") gnss(f);
        else if (type == "POSI") position(f);
        else if (type.size() == 4) {
            ++stats().ignoredRecords;
            ++stats().ignoredByType[std::string(type)];
        } else {
            skip(LogSkipReason::BadValue);
        }
    }
};

}  // namespace

LogReadResult parseIpinLog(std::string_view text, std::string_view sourceName) {
    LogReadResult result;
    Reader reader{result, 0, std::nullopt, 0.0, 0, false};
    forEachLine(text, [&](std::size_t number, std::string_view line) { reader.onLine(number, line); });
    reader.flushScan();
    if (result.stats.totalLines == result.stats.blankLines) {
        result.status = LogReadStatus::Empty;
        result.error = std::string(sourceName) + ": empty";
        return result;
    }
    sortByTime(result.log);
    return result;
}

LogReadResult readIpinLog(std::istream& in, std::string_view sourceName) {
    return logtext::parseStream(in, sourceName, [](std::string_view text, std::string_view name) {
        return parseIpinLog(text, name);
    });
}

LogReadResult readIpinLogFile(const std::string& path) {
    return logtext::readFile(path, [](std::istream& in, const std::string& name) { return readIpinLog(in, name); });
}

}  // namespace libfloor::rt
