// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Memory figures of the benchmark process itself, for the tables the benchmarks print.

#include <fstream>
#include <string>

namespace libfloor::bench {

// A Linux /proc/self/status field in MiB ("VmRSS:" resident now, "VmHWM:" peak resident so far);
// 0 where unknown.
inline double processStatusMiB(const char* field) {
    std::ifstream status("/proc/self/status");
    std::string key;
    while (status >> key) {
        if (key == field) {
            double kib = 0.0;
            status >> kib;
            return kib / 1024.0;
        }
        std::getline(status, key);
    }
    return 0.0;
}

inline double peakResidentMiB() { return processStatusMiB("VmHWM:"); }

}  // namespace libfloor::bench
