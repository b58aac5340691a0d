// SPDX-License-Identifier: Apache-2.0
#pragma once

// A sensor log read for Python (libfloor_rt.Log) and the format it was read as, which tells
// replay() how its ground truth numbers floors; and one event (libfloor_rt.Event), wrapped
// because pybind11 would otherwise convert the std::variant to its alternatives.

#include <libfloor_rt/logs/log_read_result.hpp>
#include <libfloor_rt/logs/sensor_log_file.hpp>

namespace libfloor::rt::python {

struct PyEvent {
    SensorEvent event;
};

struct ReadLog {
    SensorEventLog log;
    LogFormat format = LogFormat::Native;
    LogReadStats stats;
};

}  // namespace libfloor::rt::python
