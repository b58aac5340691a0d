// SPDX-License-Identifier: Apache-2.0
#pragma once

// Runs a Localizer over a recorded or simulated log and scores it against ground truth.

#include <libfloor_rt/evaluation/track_evaluation.hpp>
#include <libfloor_rt/localizer/localizer.hpp>
#include <libfloor_rt/sensors/sensor_events.hpp>

#include <cmath>
#include <optional>
#include <vector>

namespace libfloor::rt::test {

struct ReplayRun {
    std::vector<TrackPoint> track;
    std::size_t updates = 0;
    std::size_t elevatorRides = 0;
    std::size_t reseeds = 0;
    double rssiOffsetDb = 0.0;  // the filter's estimate after the last update
};

inline ReplayRun replayLog(const LocalizerMap& map, const SensorEventLog& log, const LocalizerConfig& config) {
    Localizer localizer(map, config);
    ReplayRun run;
    for (const SensorEvent& e : log.events) {
        if (!localizer.push(e)) continue;
        const PositionEstimate& est = localizer.estimate();
        run.track.push_back({est.tMs, est.x, est.y, est.floor, est.lost, est.fixed});
        ++run.updates;
        run.elevatorRides += localizer.lastReport().elevatorRides;
        run.reseeds += localizer.lastReport().reseeded > 0;
        run.rssiOffsetDb = localizer.lastReport().rssiOffsetDb;
    }
    return run;
}

}  // namespace libfloor::rt::test
