// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Where to add beacons or access points: a greedy search over candidate mounting places, each
// choice the one that most lowers the p90 of the expected accuracy (accuracy_map.hpp) on the
// floor it is on, with the devices chosen before it in place. Beacons are placed first, then
// access points. A step that lowers no floor's p90 ends the search for that kind of device.
//
// Candidates:
//   walls    every `candidateSpacingM` along every wall of the floor, on both faces
//            (`wallOffsetM` off the face), `wallHeightM` above the floor (at most 0.2 m under
//            the storey's height); places outside the building are left out;
//   ceiling  one per ambiguity sample of the floor (a triangle every `ambiguityCellM`), at the
//            storey's height less `ceilingGapM`.
// A proposed beacon is modelled as the bundle models beacons (log-distance from
// `beaconTxPowerDbm`, exponent 2, its own storey); a proposed access point with the empiric
// model the build gives an access point at a known position without parameters (eld-empiric,
// walls and slabs counted); both with the variance scan² + model² (no survey of them yet).
// Deterministic: ties go to the first candidate in floor, wall and position order.

#include <libfloor/diagnostics.hpp>
#include <libfloor/model/building.hpp>
#include <libfloor/plan/accuracy_map.hpp>

#include <cstddef>
#include <stop_token>
#include <string>
#include <vector>

namespace libfloor {

enum class DeviceMount { Walls, Ceiling };

struct PlacementOptions {
    int beacons = 0;
    int accessPoints = 0;
    DeviceMount mount = DeviceMount::Walls;
    double candidateSpacingM = 2.0;
    double wallHeightM = 2.5;
    double wallOffsetM = 0.1;
    double ceilingGapM = 0.3;
    double beaconTxPowerDbm = -59.0;
};

// Empty when usable, else which option is wrong and why.
std::string checkPlacementOptions(const PlacementOptions& options);

struct ProposedDevice {
    std::string id;           // "proposed-beacon-1", "proposed-ap-1" (made unique in the building)
    bool beacon = false;
    std::size_t floor = 0;    // building (and bundle) floor index
    Vec3 position;            // floor-local
    double p90BeforeM = 0.0;  // its floor's p90, before and after this device
    double p90AfterM = 0.0;
};

struct PlacementResult {
    std::vector<ProposedDevice> devices;  // in the order chosen
    std::size_t beaconCandidates = 0;
    std::size_t accessPointCandidates = 0;
    AccuracyMap before;
    AccuracyMap after;                    // with every proposed device
    std::vector<Diagnostic> diagnostics;  // "plan-no-candidates", "plan-no-improvement" (infos/warnings)
    bool cancelled = false;               // stopped on request: devices, before and after are not complete
};

// `model` is prepareAccuracyModel of the building's compiled bundle; `options` must pass
// checkPlacementOptions. `stop` is checked before every greedy step and every candidate scored
// in it: once a stop is requested the search returns with `cancelled` set.
PlacementResult proposeDevices(const Building& building, const AccuracyModel& model, const PlacementOptions& options,
                               std::stop_token stop = {});

// A copy of `building` with the devices added, each tagged `proposed` (access points without
// BSSIDs, beacons without identity: they get theirs when installed).
Building withProposedDevices(const Building& building, const std::vector<ProposedDevice>& devices,
                             const PlacementOptions& options);

}  // namespace libfloor
