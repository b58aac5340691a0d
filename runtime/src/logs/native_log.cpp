// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/logs/native_log.hpp>

#include "decimal_text.hpp"
#include "logs/log_text.hpp"

#include <libfloor_rt/sensors/mac_address.hpp>

#include <algorithm>
#include <charconv>
#include <optional>

namespace libfloor::rt {

namespace {

using namespace logtext;

void appendNumber(std::string& s, double v) {
    std::array<char, 32> buf{};
    s.append(buf.data(), decimal::formatShortest(buf.data(), buf.data() + buf.size(), v));
}

void appendInt(std::string& s, std::int64_t v) {
    std::array<char, 24> buf{};
    const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), v);
    s.append(buf.data(), r.ptr);
}

void appendVector(std::string& s, const SensorTime& t, std::string_view type, const std::array<double, 3>& v) {
    s += type;
    for (double c : v) {
        s += ' ';
        appendNumber(s, c);
    }
    if (t.sensorNs) {
        s += ' ';
        appendInt(s, *t.sensorNs);
    }
}

// A text field: '-' for empty, and never anything that would break the line apart.
void appendToken(std::string& s, std::string_view text) {
    if (text.empty()) {
        s += '-';
        return;
    }
    for (char c : text) s += (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == ',') ? '_' : c;
}

void formatInto(std::string& s, const SensorEvent& event) {
    s.clear();
    appendInt(s, timeOf(event).tMs);
    s += ' ';
    std::visit(
        [&](const auto& e) {
            using T = std::decay_t<decltype(e)>;
            if constexpr (std::is_same_v<T, AccelerometerEvent>) {
                appendVector(s, e.time, "ACC", e.value);
            } else if constexpr (std::is_same_v<T, GyroscopeEvent>) {
                appendVector(s, e.time, "GYR", e.value);
            } else if constexpr (std::is_same_v<T, MagnetometerEvent>) {
                appendVector(s, e.time, "MAG", e.value);
            } else if constexpr (std::is_same_v<T, RotationVectorEvent>) {
                appendVector(s, e.time, "ROT", e.value);
            } else if constexpr (std::is_same_v<T, BarometerEvent>) {
                s += "BAR ";
                appendNumber(s, e.pressureHpa);
                if (e.time.sensorNs) {
                    s += ' ';
                    appendInt(s, *e.time.sensorNs);
                }
            } else if constexpr (std::is_same_v<T, WifiScanEvent>) {
                s += "WIFI";
                for (const WifiReading& r : e.readings) {
                    s += ' ';
                    appendToken(s, r.bssid);
                    s += ',';
                    appendInt(s, r.rssi);
                    s += ',';
                    appendInt(s, r.frequencyMhz);
                    if (r.lastSeenMs) {
                        s += ',';
                        appendInt(s, *r.lastSeenMs);
                    }
                }
            } else if constexpr (std::is_same_v<T, BleBeaconEvent>) {
                s += "BLE ";
                appendToken(s, e.uuid);
                s += ' ';
                appendInt(s, e.major);
                s += ' ';
                appendInt(s, e.minor);
                s += ' ';
                appendToken(s, e.mac);
                s += ' ';
                appendInt(s, e.rssi);
                s += ' ';
                if (e.txPower) appendInt(s, *e.txPower); else s += '-';
            } else if constexpr (std::is_same_v<T, GpsFixEvent>) {
                s += "GPS ";
                appendNumber(s, e.latitudeDeg);
                s += ' ';
                appendNumber(s, e.longitudeDeg);
                s += ' ';
                if (e.altitudeM) appendNumber(s, *e.altitudeM); else s += '-';
                s += ' ';
                appendNumber(s, e.accuracyM);
            } else if constexpr (std::is_same_v<T, GroundTruthEvent>) {
                const bool geo = e.frame == GroundTruthFrame::Wgs84;
                s += geo ? "TRUTH_GEO " : "TRUTH ";
                appendNumber(s, geo ? e.y : e.x);  // TRUTH_GEO is "lat lon"
                s += ' ';
                appendNumber(s, geo ? e.x : e.y);
                s += ' ';
                if (e.floor) appendInt(s, *e.floor); else s += '-';
            }
        },
        event);
}

// ---- reading ----

constexpr std::size_t kMaxFields = 64;
using LineFields = Fields<kMaxFields>;

struct LineParser {
    LogReadStats& stats;
    std::size_t line;

    bool number(std::string_view text, double& out) {
        const NumberError e = parseDouble(text, out);
        if (e == NumberError::None) return true;
        stats.skip(line, toSkipReason(e));
        return false;
    }
    bool integer(std::string_view text, int& out) {
        if (parseInt(text, out)) return true;
        double d = 0.0;
        stats.skip(line, parseDouble(text, d) == NumberError::NotFinite ? LogSkipReason::NotFinite : LogSkipReason::NotANumber);
        return false;
    }
    bool fieldCount(const LineFields& f, std::size_t min, std::size_t max) {
        if (f.count < min) {
            stats.skip(line, LogSkipReason::TooFewFields);
            return false;
        }
        if (f.count > max) {
            stats.skip(line, LogSkipReason::TooManyFields);
            return false;
        }
        return true;
    }
    bool bad() {
        stats.skip(line, LogSkipReason::BadValue);
        return false;
    }
    std::nullopt_t skip(LogSkipReason reason) {
        stats.skip(line, reason);
        return std::nullopt;
    }
};

bool readVector(LineParser& p, const LineFields& f, SensorTime& t, std::array<double, 3>& v) {
    if (!p.fieldCount(f, 5, 6)) return false;
    for (std::size_t i = 0; i < 3; ++i) {
        if (!p.number(f.at[2 + i], v[i])) return false;
    }
    if (f.count == 6) {
        std::int64_t ns = 0;
        if (!parseInt64(f.at[5], ns)) return p.bad();
        t.sensorNs = ns;
    }
    return true;
}

std::optional<SensorEvent> parseRecord(LineParser& p, const LineFields& f, std::int64_t tMs, std::string_view line) {
    const std::string_view type = f.at[1];
    SensorTime time{tMs, std::nullopt};
    if (type == "ACC" || type == "GYR" || type == "MAG" || type == "ROT") {
        std::array<double, 3> v{};
        if (!readVector(p, f, time, v)) return std::nullopt;
        if (type == "ACC") return AccelerometerEvent{time, v};
        if (type == "GYR") return GyroscopeEvent{time, v};
        if (type == "ROT") {
            if (v[0] * v[0] + v[1] * v[1] + v[2] * v[2] > 1.0 + 1e-6) return p.skip(LogSkipReason::BadValue);
            return RotationVectorEvent{time, v};
        }
        return MagnetometerEvent{time, v};
    }
    if (type == "BAR") {
        if (!p.fieldCount(f, 3, 4)) return std::nullopt;
        BarometerEvent e{time, 0.0};
        if (!p.number(f.at[2], e.pressureHpa)) return std::nullopt;
        if (!(e.pressureHpa > 0.0)) return p.skip(LogSkipReason::BadValue);
        if (f.count == 4) {
            std::int64_t ns = 0;
            if (!parseInt64(f.at[3], ns)) return p.skip(LogSkipReason::BadValue);
            e.time.sensorNs = ns;
        }
        return e;
    }
    if (type == "WIFI") {
        // One token per reading; scans can have hundreds, so the tokens are walked here rather
        // than taken from the (bounded) field array.
        WifiScanEvent e{time, {}};
        std::string_view rest = line.substr(static_cast<std::size_t>(f.at[1].data() + f.at[1].size() - line.data()));
        while (true) {
            const std::size_t begin = rest.find_first_not_of(' ');
            if (begin == std::string_view::npos) break;
            rest.remove_prefix(begin);
            const std::size_t end = std::min(rest.find(' '), rest.size());
            const std::string_view token = rest.substr(0, end);
            rest.remove_prefix(end);
            const Fields<5> r = split<5>(token, ',', false);
            if (r.count < 3) return p.skip(LogSkipReason::TooFewFields);
            if (r.count > 4) return p.skip(LogSkipReason::TooManyFields);
            WifiReading w;
            if (!parseMacAddress(r.at[0])) return p.skip(LogSkipReason::BadValue);
            w.bssid = std::string(r.at[0]);
            for (char& c : w.bssid) c = static_cast<char>(c >= 'A' && c <= 'F' ? c - 'A' + 'a' : c);
            if (!p.integer(r.at[1], w.rssi) || !p.integer(r.at[2], w.frequencyMhz)) return std::nullopt;
            if (w.rssi >= 0 || w.rssi < -150 || w.frequencyMhz <= 0) return p.skip(LogSkipReason::BadValue);
            if (r.count == 4) {
                std::int64_t seen = 0;
                if (!parseInt64(r.at[3], seen)) return p.skip(LogSkipReason::NotANumber);
                w.lastSeenMs = seen;
            }
            e.readings.push_back(std::move(w));
        }
        return e;
    }
    if (type == "BLE") {
        if (!p.fieldCount(f, 8, 8)) return std::nullopt;
        BleBeaconEvent e;
        e.time = time;
        if (f.at[2] != "-") e.uuid = std::string(f.at[2]);
        if (!p.integer(f.at[3], e.major) || !p.integer(f.at[4], e.minor)) return std::nullopt;
        if (f.at[5] != "-") {
            if (!parseMacAddress(f.at[5])) return p.skip(LogSkipReason::BadValue);
            e.mac = std::string(f.at[5]);
        }
        if (!p.integer(f.at[6], e.rssi)) return std::nullopt;
        if (f.at[7] != "-") {
            int tx = 0;
            if (!p.integer(f.at[7], tx)) return std::nullopt;
            e.txPower = tx;
        }
        if ((e.uuid.empty() && e.mac.empty()) || e.rssi >= 0) return p.skip(LogSkipReason::BadValue);
        return e;
    }
    if (type == "GPS") {
        if (!p.fieldCount(f, 6, 6)) return std::nullopt;
        GpsFixEvent e;
        e.time = time;
        if (!p.number(f.at[2], e.latitudeDeg) || !p.number(f.at[3], e.longitudeDeg)) return std::nullopt;
        if (f.at[4] != "-") {
            double alt = 0.0;
            if (!p.number(f.at[4], alt)) return std::nullopt;
            e.altitudeM = alt;
        }
        if (!p.number(f.at[5], e.accuracyM)) return std::nullopt;
        if (std::abs(e.latitudeDeg) > 90.0 || std::abs(e.longitudeDeg) > 180.0 || e.accuracyM < 0.0) return p.skip(LogSkipReason::BadValue);
        return e;
    }
    if (type == "TRUTH" || type == "TRUTH_GEO") {
        if (!p.fieldCount(f, 4, 5)) return std::nullopt;
        GroundTruthEvent e;
        e.time = time;
        double a = 0.0;
        double b = 0.0;
        if (!p.number(f.at[2], a) || !p.number(f.at[3], b)) return std::nullopt;
        if (f.count == 5 && f.at[4] != "-") {
            int floor = 0;
            if (!p.integer(f.at[4], floor)) return std::nullopt;
            e.floor = floor;
        }
        if (type == "TRUTH_GEO") {
            if (std::abs(a) > 90.0 || std::abs(b) > 180.0) return p.skip(LogSkipReason::BadValue);
            e.frame = GroundTruthFrame::Wgs84;
            e.x = b;
            e.y = a;
        } else {
            e.x = a;
            e.y = b;
        }
        return e;
    }
    ++p.stats.ignoredRecords;
    ++p.stats.ignoredByType[std::string(type)];
    return std::nullopt;
}

}  // namespace

NativeLogWriter::NativeLogWriter(std::ostream& out) : m_out(out) {
    m_out << kNativeLogMagic << ' ' << kNativeLogVersion << '\n';
}

void NativeLogWriter::write(const SensorEvent& event) {
    formatInto(m_line, event);
    m_line += '\n';
    m_out << m_line;
}

void NativeLogWriter::comment(std::string_view text) {
    m_out << "# ";
    for (char c : text) m_out << ((c == '\n' || c == '\r') ? ' ' : c);
    m_out << '\n';
}

std::string formatNativeLogLine(const SensorEvent& event) {
    std::string s;
    formatInto(s, event);
    return s;
}

bool writeNativeLog(std::ostream& out, const SensorEventLog& log) {
    NativeLogWriter writer(out);
    for (const SensorEvent& e : log.events) writer.write(e);
    return writer.good();
}

std::string toNativeLogText(const SensorEventLog& log) {
    std::string text = std::string(kNativeLogMagic) + " " + std::to_string(kNativeLogVersion) + "\n";
    for (const SensorEvent& e : log.events) {
        text += formatNativeLogLine(e);
        text += '\n';
    }
    return text;
}

LogReadResult parseNativeLog(std::string_view text, std::string_view sourceName) {
    LogReadResult result;
    LogReadStats& stats = result.stats;
    bool headerSeen = false;
    bool failed = false;
    std::int64_t previousT = 0;
    bool anyEvent = false;
    forEachLine(text, [&](std::size_t number, std::string_view line) {
        ++stats.totalLines;
        if (failed) return;
        if (line.find_first_not_of(" \t") == std::string_view::npos) {
            ++stats.blankLines;
            return;
        }
        if (!headerSeen) {
            const Fields<3> h = split<3>(line, ' ', true);
            int version = 0;
            if (h.count != 2 || h.at[0] != kNativeLogMagic || !parseInt(h.at[1], version)) {
                result.status = LogReadStatus::NotThisFormat;
                result.error = std::string(sourceName) + ": line " + std::to_string(number) + ": not a '" +
                               std::string(kNativeLogMagic) + " <version>' header";
                failed = true;
                return;
            }
            if (version > kNativeLogVersion) {
                result.status = LogReadStatus::VersionTooNew;
                result.error = std::string(sourceName) + ": format version " + std::to_string(version) +
                               " is newer than this reader (" + std::to_string(kNativeLogVersion) + ")";
                failed = true;
                return;
            }
            headerSeen = true;
            ++stats.commentLines;
            return;
        }
        if (line.front() == '#') {
            ++stats.commentLines;
            return;
        }
        const LineFields f = split<kMaxFields>(line, ' ', true);
        LineParser p{stats, number};
        if (f.count < 2) {
            stats.skip(number, LogSkipReason::TooFewFields);
            return;
        }
        std::int64_t tMs = 0;
        if (!parseInt64(f.at[0], tMs) || tMs < 0) {
            stats.skip(number, LogSkipReason::BadTimestamp);
            return;
        }
        if (std::optional<SensorEvent> event = parseRecord(p, f, tMs, line)) {
            if (anyEvent && tMs < previousT) ++stats.outOfOrder;
            previousT = tMs;
            anyEvent = true;
            result.log.events.push_back(std::move(*event));
            ++stats.events;
        }
    });
    if (failed) {
        result.log.events.clear();
        return result;
    }
    if (stats.totalLines == stats.blankLines) {
        result.status = LogReadStatus::Empty;
        result.error = std::string(sourceName) + ": empty";
        return result;
    }
    sortByTime(result.log);
    return result;
}

LogReadResult readNativeLog(std::istream& in, std::string_view sourceName) {
    return logtext::parseStream(in, sourceName, [](std::string_view text, std::string_view name) {
        return parseNativeLog(text, name);
    });
}

LogReadResult readNativeLogFile(const std::string& path) {
    return logtext::readFile(path, [](std::istream& in, const std::string& name) { return readNativeLog(in, name); });
}

}  // namespace libfloor::rt
