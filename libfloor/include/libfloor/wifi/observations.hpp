// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Reference readings sorted by access point: what the models are fitted to and scored on.
// Readings are matched to an AccessPoint by BSSID (case-insensitive); when several BSSIDs of one
// AccessPoint (virtual APs of one radio, thesis 2.7.7) appear in one scan, their mean counts as
// one reading.

#include <libfloor/diagnostics.hpp>
#include <libfloor/model/building.hpp>
#include <libfloor/model/references.hpp>
#include <libfloor/wifi/wifi_environment.hpp>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace libfloor {

// A place readings were taken at: one static reference, or one position along a walk.
struct ObservationPlace {
    std::string sourceId;  // the reference's or walk's id
    std::size_t floor = 0; // environment floor index
    Vec3 position;         // absolute
};

struct ApReading {
    std::uint32_t place = 0;
    double rssi = 0.0;
};

struct ObservationSet {
    std::vector<ObservationPlace> places;
    std::vector<std::vector<ApReading>> readings;  // per building.accessPoints entry, in sample order
};

// Samples on an unknown floor or at a non-finite position are left out with an error naming
// the sample's source (its id and JSON pointer); non-finite RSSIs with a warning.
ObservationSet collectObservations(const WifiEnvironment& environment, const Building& building,
                                   const std::vector<ReferenceSample>& samples, std::vector<Diagnostic>& diagnostics);

// For surveys of buildings whose access points are not mapped (positions to be estimated):
// adds one AccessPoint per BSSID not yet in the building that has at least `minReadings`
// readings in the samples, in BSSID order, with id "ap-" + the BSSID's hex digits (made unique
// with a suffix if taken). Returns how many were added.
int addAccessPointsForUnknownBssids(Building& building, const std::vector<ReferenceSample>& samples, int minReadings);

// "AA:BB:..." → "aa:bb:...".
std::string normalizeBssid(const std::string& bssid);

}  // namespace libfloor
