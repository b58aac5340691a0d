// SPDX-License-Identifier: Apache-2.0
#pragma once

// Reader for the logfiles of the IPIN competitions' "GetSensorData" app (../shared/spec/
// log-formats.md): ';'-separated records "TYPE;AppTimestamp(s);...", '%' comment lines.
// Kept: ACCE, GYRO, MAGN, PRES (with their SensorTimestamp as the sensor clock), WIFI (the
// consecutive lines of one AppTimestamp form one scan), BLE4 (iBeacon and Eddystone), GNSS and
// POSI (ground truth: WGS-84 and floor). Other types are counted as ignored. tMs is the
// AppTimestamp in milliseconds (rounded).

#include <libfloor_rt/logs/log_read_result.hpp>

#include <istream>
#include <string>
#include <string_view>

namespace libfloor::rt {

LogReadResult parseIpinLog(std::string_view text, std::string_view sourceName = "log");
LogReadResult readIpinLog(std::istream& in, std::string_view sourceName = "stream");
LogReadResult readIpinLogFile(const std::string& path);

}  // namespace libfloor::rt
