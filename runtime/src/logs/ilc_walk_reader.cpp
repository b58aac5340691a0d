// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/logs/ilc_walk_reader.hpp>

#include "decimal_text.hpp"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <system_error>
#include <utility>

namespace libfloor::rt {

std::string_view toString(IlcSkipReason reason) noexcept {
    switch (reason) {
    case IlcSkipReason::TooFewFields: return "too-few-fields";
    case IlcSkipReason::TooManyFields: return "too-many-fields";
    case IlcSkipReason::BadTimestamp: return "bad-timestamp";
    case IlcSkipReason::NotANumber: return "not-a-number";
    case IlcSkipReason::RunTogether: return "run-together";
    case IlcSkipReason::BadHeader: return "bad-header";
    }
    return "unknown";
}

namespace {

constexpr std::size_t kMaxFields = 12;
constexpr std::size_t kTimeDigits = 13;  // unix milliseconds from 2001 to 2286
constexpr std::string_view kTypeMarker = "\tTYPE_";

// A line cut at its tabs; `count` may exceed kMaxFields (the rest are not kept).
struct Fields {
    std::array<std::string_view, kMaxFields> at{};
    std::size_t count = 0;
};

Fields splitTabs(std::string_view line) {
    Fields fields;
    std::size_t start = 0;
    while (true) {
        const std::size_t tab = line.find('\t', start);
        const std::string_view field = line.substr(start, tab == std::string_view::npos ? std::string_view::npos : tab - start);
        if (fields.count < kMaxFields) fields.at[fields.count] = field;
        ++fields.count;
        if (tab == std::string_view::npos) break;
        start = tab + 1;
    }
    // A trailing tab adds no value (some writers end lines with one).
    while (fields.count > 0 && fields.count <= kMaxFields && fields.at[fields.count - 1].empty()) --fields.count;
    return fields;
}

bool parseInt64(std::string_view text, std::int64_t& out) {
    if (text.empty()) return false;
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, out);
    return ec == std::errc{} && ptr == end;
}

bool parseInt(std::string_view text, int& out) {
    if (text.empty()) return false;
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, out);
    return ec == std::errc{} && ptr == end;
}

bool parseDouble(std::string_view text, double& out) {
    if (text.empty()) return false;
    return decimal::parseWhole(text, out) && std::isfinite(out);
}

std::string lowerCase(std::string_view text) {
    std::string out(text);
    for (char& c : out) {
        if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
    }
    return out;
}

bool isDigit(char c) { return c >= '0' && c <= '9'; }

enum class RecordKind {
    Accelerometer,
    Gyroscope,
    MagneticField,
    RotationVector,
    AccelerometerUncalibrated,
    GyroscopeUncalibrated,
    MagneticFieldUncalibrated,
    Wifi,
    Beacon,
    Waypoint,
    Ignored,  // a well-formed record of a type this reader does not keep
};

struct RecordType {
    std::string_view name;
    RecordKind kind;
    std::size_t values;  // fields after the type
};

constexpr std::array<RecordType, 10> kRecordTypes{{
    {"TYPE_ACCELEROMETER", RecordKind::Accelerometer, 4},
    {"TYPE_GYROSCOPE", RecordKind::Gyroscope, 4},
    {"TYPE_MAGNETIC_FIELD", RecordKind::MagneticField, 4},
    {"TYPE_ROTATION_VECTOR", RecordKind::RotationVector, 4},
    {"TYPE_ACCELEROMETER_UNCALIBRATED", RecordKind::AccelerometerUncalibrated, 7},
    {"TYPE_GYROSCOPE_UNCALIBRATED", RecordKind::GyroscopeUncalibrated, 7},
    {"TYPE_MAGNETIC_FIELD_UNCALIBRATED", RecordKind::MagneticFieldUncalibrated, 7},
    {"TYPE_WIFI", RecordKind::Wifi, 5},
    {"TYPE_BEACON", RecordKind::Beacon, 8},
    {"TYPE_WAYPOINT", RecordKind::Waypoint, 2},
}};

// One record, checked but not yet stored: a damaged line is stored all or nothing.
struct ParsedRecord {
    RecordKind kind = RecordKind::Ignored;
    std::int64_t tMs = 0;
    std::string_view typeName;
    std::array<double, 6> numbers{};
    int accuracy = 0;
    IlcWifiReading wifi;
    IlcBeaconReading beacon;
};

struct ParsedHeader {
    std::vector<std::pair<std::string_view, std::string_view>> pairs;
};

struct ParsedPiece {
    bool isHeader = false;
    ParsedHeader header;
    ParsedRecord record;
};

bool parseNumbers(const Fields& f, std::size_t first, std::size_t n, std::array<double, 6>& out) {
    for (std::size_t i = 0; i < n; ++i) {
        if (!parseDouble(f.at[first + i], out[i])) return false;
    }
    return true;
}

std::optional<IlcSkipReason> parseRecord(std::string_view text, ParsedRecord& record) {
    const Fields f = splitTabs(text);
    if (f.count < 2) return IlcSkipReason::TooFewFields;
    if (!parseInt64(f.at[0], record.tMs) || record.tMs < 0) return IlcSkipReason::BadTimestamp;
    record.typeName = f.at[1];
    const RecordType* type = nullptr;
    for (const RecordType& candidate : kRecordTypes) {
        if (candidate.name == f.at[1]) type = &candidate;
    }
    if (type == nullptr) {
        record.kind = RecordKind::Ignored;
        return std::nullopt;
    }
    record.kind = type->kind;
    const std::size_t values = f.count - 2;
    if (values < type->values) return IlcSkipReason::TooFewFields;
    if (values > type->values) return IlcSkipReason::TooManyFields;
    switch (type->kind) {
    case RecordKind::Accelerometer:
    case RecordKind::Gyroscope:
    case RecordKind::MagneticField:
    case RecordKind::RotationVector:
        if (!parseNumbers(f, 2, 3, record.numbers) || !parseInt(f.at[5], record.accuracy)) return IlcSkipReason::NotANumber;
        break;
    case RecordKind::AccelerometerUncalibrated:
    case RecordKind::GyroscopeUncalibrated:
    case RecordKind::MagneticFieldUncalibrated:
        if (!parseNumbers(f, 2, 6, record.numbers) || !parseInt(f.at[8], record.accuracy)) return IlcSkipReason::NotANumber;
        break;
    case RecordKind::Wifi:
        record.wifi.ssid = std::string(f.at[2]);
        record.wifi.bssid = lowerCase(f.at[3]);
        if (record.wifi.bssid.empty() || !parseInt(f.at[4], record.wifi.rssi) || !parseInt(f.at[5], record.wifi.frequency)
            || !parseInt64(f.at[6], record.wifi.lastSeenMs)) {
            return IlcSkipReason::NotANumber;
        }
        break;
    case RecordKind::Beacon:
        record.beacon.tMs = record.tMs;
        record.beacon.uuid = lowerCase(f.at[2]);
        record.beacon.mac = lowerCase(f.at[8]);
        if (!parseInt(f.at[3], record.beacon.major) || !parseInt(f.at[4], record.beacon.minor)
            || !parseInt(f.at[5], record.beacon.txPower) || !parseInt(f.at[6], record.beacon.rssi)
            || !parseDouble(f.at[7], record.beacon.distance) || !parseInt64(f.at[9], record.beacon.timeMs)) {
            return IlcSkipReason::NotANumber;
        }
        break;
    case RecordKind::Waypoint:
        if (!parseNumbers(f, 2, 2, record.numbers)) return IlcSkipReason::NotANumber;
        break;
    case RecordKind::Ignored: break;
    }
    return std::nullopt;
}

std::optional<IlcSkipReason> parseHeader(std::string_view text, ParsedHeader& header) {
    const Fields f = splitTabs(text);
    if (f.count > kMaxFields) return IlcSkipReason::BadHeader;
    // The first field is "#" (or "#" glued to the first pair by a sloppy writer).
    for (std::size_t i = 0; i < f.count; ++i) {
        std::string_view field = f.at[i];
        if (i == 0) {
            field.remove_prefix(1);
            if (field.empty()) continue;
        }
        if (field.empty()) continue;
        const std::size_t colon = field.find(':');
        if (colon == std::string_view::npos || colon == 0) return IlcSkipReason::BadHeader;
        header.pairs.emplace_back(field.substr(0, colon), field.substr(colon + 1));
    }
    return std::nullopt;
}

// Where a missing newline glued records together: each later "<13 digits>\tTYPE_" starts a
// record. Fills `pieces` (just the line when it is whole).
void splitRunTogether(std::string_view line, std::vector<std::string_view>& pieces) {
    pieces.clear();
    std::size_t pieceStart = 0;
    std::size_t search = 0;
    while (true) {
        const std::size_t marker = line.find(kTypeMarker, search);
        if (marker == std::string_view::npos) break;
        search = marker + 1;
        if (marker <= pieceStart + kTimeDigits) continue;  // the piece's own type
        const std::size_t timeStart = marker - kTimeDigits;
        bool digits = true;
        for (std::size_t i = timeStart; i < marker; ++i) digits = digits && isDigit(line[i]);
        if (!digits) continue;
        pieces.push_back(line.substr(pieceStart, timeStart - pieceStart));
        pieceStart = timeStart;
    }
    pieces.push_back(line.substr(pieceStart));
}

class WalkBuilder {
public:
    explicit WalkBuilder(IlcWalkReadResult& result) : m_result(result) {}

    void addLine(std::string_view line) {
        IlcReadStats& stats = m_result.stats;
        ++stats.totalLines;
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        if (line.find_first_not_of(" \t") == std::string_view::npos) {
            ++stats.blankLines;
            return;
        }
        std::vector<std::string_view>& pieces = m_pieces;
        splitRunTogether(line, pieces);
        if (m_parsed.size() < pieces.size()) m_parsed.resize(pieces.size());
        std::vector<ParsedPiece>& parsed = m_parsed;
        for (std::size_t i = 0; i < pieces.size(); ++i) {
            // A piece that is empty or lost its time to the split is not a recoverable record.
            std::optional<IlcSkipReason> reason;
            parsed[i].isHeader = false;
            parsed[i].header.pairs.clear();
            if (pieces[i].empty()) {
                reason = IlcSkipReason::TooFewFields;
            } else if (pieces[i].front() == '#') {
                parsed[i].isHeader = true;
                reason = parseHeader(pieces[i], parsed[i].header);
            } else {
                reason = parseRecord(pieces[i], parsed[i].record);
            }
            if (reason) {
                skip(pieces.size() > 1 ? IlcSkipReason::RunTogether : *reason);
                return;
            }
        }
        if (pieces.size() > 1) ++stats.runTogetherLines;
        for (std::size_t i = 0; i < pieces.size(); ++i) {
            ParsedPiece& piece = parsed[i];
            if (piece.isHeader) {
                ++stats.headerLines;
                storeHeader(piece.header);
            } else {
                // Header pieces of a run-together line are not records (counted as header lines).
                if (pieces.size() > 1) ++stats.recoveredRecords;
                storeRecord(piece.record);
            }
        }
    }

    void finish() {
        IlcWalk& walk = m_result.walk;
        walk.wifiScans.reserve(m_scans.size());
        for (auto& [time, scan] : m_scans) walk.wifiScans.push_back(std::move(scan));
    }

private:
    void skip(IlcSkipReason reason) {
        IlcReadStats& stats = m_result.stats;
        ++stats.skippedLines;
        ++stats.skippedByReason[reason];
        if (stats.firstSkipped.size() < IlcReadStats::kMaxListedSkips) stats.firstSkipped.push_back({stats.totalLines, reason});
    }

    void storeHeader(const ParsedHeader& header) {
        IlcWalkHeader& h = m_result.walk.header;
        const bool sensorLine = !header.pairs.empty() && header.pairs.front().first == "type";
        if (sensorLine) {
            IlcSensorInfo sensor;
            for (const auto& [key, value] : header.pairs) {
                // Unparsable numbers stay 0: sensor details are informative only.
                if (key == "type") parseInt(value, sensor.type);
                else if (key == "name") sensor.name = std::string(value);
                else if (key == "vendor") sensor.vendor = std::string(value);
                else if (key == "resolution") parseDouble(value, sensor.resolution);
                else if (key == "power") parseDouble(value, sensor.power);
                else if (key == "maximumRange") parseDouble(value, sensor.maximumRange);
            }
            h.sensors.push_back(std::move(sensor));
            return;
        }
        for (const auto& [key, value] : header.pairs) {
            std::int64_t time = 0;
            if (key == "startTime" && parseInt64(value, time)) h.startTimeMs = time;
            else if (key == "endTime" && parseInt64(value, time)) h.endTimeMs = time;
            else if (key == "SiteID") h.siteId = std::string(value);
            else if (key == "SiteName") h.siteName = std::string(value);
            else if (key == "FloorId") h.floorId = std::string(value);
            else if (key == "FloorName") h.floorName = std::string(value);
            else if (key == "Brand") h.brand = std::string(value);
            else if (key == "Model") h.model = std::string(value);
            else if (key == "AndroidName") h.androidVersion = std::string(value);
        }
    }

    static IlcSensorSample sample(const ParsedRecord& r) {
        return {r.tMs, {r.numbers[0], r.numbers[1], r.numbers[2]}, r.accuracy};
    }

    static IlcUncalibratedSample uncalibrated(const ParsedRecord& r) {
        return {r.tMs, {r.numbers[0], r.numbers[1], r.numbers[2]}, {r.numbers[3], r.numbers[4], r.numbers[5]}, r.accuracy};
    }

    void storeRecord(ParsedRecord& r) {
        IlcWalk& walk = m_result.walk;
        IlcReadStats& stats = m_result.stats;
        if (r.kind == RecordKind::Ignored) {
            ++stats.ignoredRecords;
            ++stats.ignoredByType[std::string(r.typeName)];
            return;
        }
        ++stats.records;
        switch (r.kind) {
        case RecordKind::Accelerometer: walk.accelerometer.push_back(sample(r)); break;
        case RecordKind::Gyroscope: walk.gyroscope.push_back(sample(r)); break;
        case RecordKind::MagneticField: walk.magneticField.push_back(sample(r)); break;
        case RecordKind::RotationVector: walk.rotationVector.push_back(sample(r)); break;
        case RecordKind::AccelerometerUncalibrated: walk.accelerometerUncalibrated.push_back(uncalibrated(r)); break;
        case RecordKind::GyroscopeUncalibrated: walk.gyroscopeUncalibrated.push_back(uncalibrated(r)); break;
        case RecordKind::MagneticFieldUncalibrated: walk.magneticFieldUncalibrated.push_back(uncalibrated(r)); break;
        case RecordKind::Wifi: {
            IlcWifiScan& scan = m_scans[r.tMs];
            scan.tMs = r.tMs;
            scan.readings.push_back(std::move(r.wifi));
            break;
        }
        case RecordKind::Beacon: walk.beacons.push_back(std::move(r.beacon)); break;
        case RecordKind::Waypoint: walk.waypoints.push_back({r.tMs, r.numbers[0], r.numbers[1]}); break;
        case RecordKind::Ignored: break;
        }
    }

    IlcWalkReadResult& m_result;
    std::vector<std::string_view> m_pieces;  // reused from line to line: no allocation per line
    std::vector<ParsedPiece> m_parsed;
    std::map<std::int64_t, IlcWifiScan> m_scans;  // ordered: scans come out in time order
};

// Reads the rest of a stream in blocks; false when the stream fails (not at its end).
bool readAll(std::istream& in, std::string& text) {
    try {
        std::array<char, 1 << 16> block{};
        while (in) {
            in.read(block.data(), static_cast<std::streamsize>(block.size()));
            text.append(block.data(), static_cast<std::size_t>(in.gcount()));
        }
        return !in.bad();
    } catch (const std::exception&) {
        return false;
    }
}

}  // namespace

IlcWalkReadResult parseIlcWalk(std::string_view text, std::string_view sourceName) {
    IlcWalkReadResult result;
    if (text.empty()) {
        result.status = IlcReadStatus::Empty;
        result.error = "walk file '" + std::string(sourceName) + "' is empty";
        return result;
    }
    try {
        WalkBuilder builder(result);
        std::size_t start = 0;
        while (start < text.size()) {
            const std::size_t newline = text.find('\n', start);
            const std::size_t end = newline == std::string_view::npos ? text.size() : newline;
            builder.addLine(text.substr(start, end - start));
            start = end + 1;
        }
        builder.finish();
    } catch (const std::bad_alloc&) {
        IlcWalkReadResult failed;
        failed.status = IlcReadStatus::ReadFailed;
        failed.error = "out of memory while reading walk file '" + std::string(sourceName) + "'";
        return failed;
    }
    return result;
}

IlcWalkReadResult readIlcWalk(std::istream& in, std::string_view sourceName) {
    std::string text;
    if (!readAll(in, text)) {
        IlcWalkReadResult failed;
        failed.status = IlcReadStatus::ReadFailed;
        failed.error = "reading walk file '" + std::string(sourceName) + "' failed";
        return failed;
    }
    return parseIlcWalk(text, sourceName);
}

IlcWalkReadResult readIlcWalkFile(const std::string& path) {
    IlcWalkReadResult failed;
    failed.status = IlcReadStatus::CannotOpen;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) {
        failed.error = std::filesystem::exists(path, ec) ? "walk file '" + path + "' is not a regular file"
                                                         : "walk file '" + path + "' does not exist";
        return failed;
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        failed.error = "cannot open walk file '" + path + "'";
        return failed;
    }
    std::string text;
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    if (!ec) text.reserve(static_cast<std::size_t>(size));
    if (!readAll(in, text)) {
        failed.status = IlcReadStatus::ReadFailed;
        failed.error = "reading walk file '" + path + "' failed";
        return failed;
    }
    return parseIlcWalk(text, path);
}

}  // namespace libfloor::rt
