// SPDX-License-Identifier: GPL-3.0-or-later
#include <libfloor/generate/building_generator.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace libfloor {

namespace {

const Floor& requireFloor(const Building& building, const std::string& floorId, const char* role) {
    const Floor* floor = findFloor(building, floorId);
    if (floor == nullptr) {
        throw std::invalid_argument(std::string("survey model: the ") + role + " floor '" + floorId +
                                    "' is not a floor of building '" + building.id + "'");
    }
    return *floor;
}

}  // namespace

double predictSurveyRssi(const Building& building, const SurveyModel& model,
                         const std::string& transmitterFloor, Vec3 transmitter,
                         const std::string& receiverFloor, Vec3 receiver) {
    const Floor& txFloor = requireFloor(building, transmitterFloor, "transmitter");
    const Floor& rxFloor = requireFloor(building, receiverFloor, "receiver");
    const Vec3 tx{transmitter.x, transmitter.y, txFloor.elevation + transmitter.z};
    const Vec3 rx{receiver.x, receiver.y, rxFloor.elevation + receiver.z};
    // Clamped at the reference distance: the model is not meant for the near field.
    const double d = std::max(1.0, distance(tx, rx));
    const double low = std::min(tx.z, rx.z);
    const double high = std::max(tx.z, rx.z);
    int slabsCrossed = 0;
    for (const Floor& floor : building.floors) {
        if (floor.elevation > low && floor.elevation <= high) ++slabsCrossed;
    }
    return model.txPower - 10.0 * model.exponent * std::log10(d) -
           model.floorAttenuation * static_cast<double>(slabsCrossed);
}

int surveyFrequency(std::size_t accessPointIndex, std::size_t bssidIndex) {
    static constexpr std::array<int, 3> kBand24 = {2412, 2437, 2462};        // channels 1, 6, 11
    static constexpr std::array<int, 4> kBand5 = {5180, 5200, 5220, 5240};   // channels 36..48
    if (bssidIndex % 2 == 0) return kBand24[accessPointIndex % kBand24.size()];
    return kBand5[accessPointIndex % kBand5.size()];
}

}  // namespace libfloor
