// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/sensors/sensor_events.hpp>

#include <algorithm>

namespace libfloor::rt {

const SensorTime& timeOf(const SensorEvent& event) noexcept {
    return std::visit([](const auto& e) -> const SensorTime& { return e.time; }, event);
}

void sortByTime(SensorEventLog& log) {
    std::stable_sort(log.events.begin(), log.events.end(), [](const SensorEvent& a, const SensorEvent& b) {
        return timeOf(a).tMs < timeOf(b).tMs;
    });
}

std::vector<GroundTruthEvent> groundTruthOf(const SensorEventLog& log) {
    std::vector<GroundTruthEvent> truth;
    for (const SensorEvent& event : log.events) {
        if (const auto* gt = std::get_if<GroundTruthEvent>(&event)) truth.push_back(*gt);
    }
    return truth;
}

}  // namespace libfloor::rt
