// SPDX-License-Identifier: Apache-2.0
#pragma once

// The runtime's own sensor-log format (docs/native-log-format.md): text, one event a line,
// "t_ms TYPE values...", after a "floor-sensor-log 1" header line. Numbers are written in the
// shortest form that reads back to the same double, so a log survives a write/read round trip
// exactly.

#include <libfloor_rt/logs/log_read_result.hpp>
#include <libfloor_rt/sensors/sensor_events.hpp>

#include <istream>
#include <ostream>
#include <string>
#include <string_view>

namespace libfloor::rt {

inline constexpr std::string_view kNativeLogMagic = "floor-sensor-log";
inline constexpr int kNativeLogVersion = 1;

// Streams events out as they come (an app's recorder); writes the header on construction.
class NativeLogWriter {
public:
    explicit NativeLogWriter(std::ostream& out);
    void write(const SensorEvent& event);
    void comment(std::string_view text);  // "# text" (line breaks in text become spaces)
    bool good() const { return static_cast<bool>(m_out); }

private:
    std::ostream& m_out;
    std::string m_line;  // reused for every event
};

// The one line (without newline) an event is written as.
std::string formatNativeLogLine(const SensorEvent& event);

bool writeNativeLog(std::ostream& out, const SensorEventLog& log);
std::string toNativeLogText(const SensorEventLog& log);

LogReadResult parseNativeLog(std::string_view text, std::string_view sourceName = "log");
LogReadResult readNativeLog(std::istream& in, std::string_view sourceName = "stream");
LogReadResult readNativeLogFile(const std::string& path);

}  // namespace libfloor::rt
