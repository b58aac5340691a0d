// SPDX-License-Identifier: GPL-3.0-or-later
#include <libfloor/generate/building_generator.hpp>
#include <libfloor/generate/seeded_random.hpp>
#include <libfloor/model/ids.hpp>
#include <libfloor/model/references.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace libfloor {

namespace {

constexpr std::int64_t kReferenceSpacingMs = 60000;
constexpr std::int64_t kScanSpacingMs = 2000;
constexpr int kAttemptsPerReference = 100000;

void checkModel(const SurveyModel& model) {
    if (!(model.noiseSigma >= 0.0) || !std::isfinite(model.noiseSigma)) {
        throw std::invalid_argument("survey: the noise sigma must be a finite number >= 0 dB, got " +
                                    std::to_string(model.noiseSigma));
    }
    if (!std::isfinite(model.txPower) || !std::isfinite(model.exponent) ||
        !std::isfinite(model.floorAttenuation) || !std::isfinite(model.sensitivity)) {
        throw std::invalid_argument("survey: the model's txPower, exponent, floorAttenuation and "
                                    "sensitivity must be finite numbers");
    }
}

// One scan of every transmitter that has a position, in transmitter and BSSID order. A noise value
// is drawn for every BSSID, reported or not, so one weak AP does not shift all later draws.
WifiScan makeScan(const Building& building, const std::vector<AccessPoint>& transmitters,
                  const std::string& receiverFloor, Vec3 receiver, std::int64_t timeMs,
                  const SurveyModel& model, SeededRandom& random) {
    WifiScan scan;
    scan.timeMs = timeMs;
    for (std::size_t i = 0; i < transmitters.size(); ++i) {
        const AccessPoint& ap = transmitters[i];
        if (!ap.position || findFloor(building, ap.floor) == nullptr) continue;
        const double predicted =
            predictSurveyRssi(building, model, ap.floor, *ap.position, receiverFloor, receiver);
        for (std::size_t k = 0; k < ap.bssids.size(); ++k) {
            const double rssi = std::round(predicted + model.noiseSigma * random.gaussian());
            if (rssi < model.sensitivity) continue;
            scan.readings.push_back({ap.bssids[k], rssi, surveyFrequency(i, k)});
        }
    }
    return scan;
}

struct FloorBox {
    const Floor* floor = nullptr;
    Vec2 low;
    Vec2 high;
    double area = 0.0;
};

// Bounding boxes of the add polygons: uniform points in them, kept when walkable, are uniform over
// the walkable area; choosing a floor by its box area keeps that true across floors.
std::vector<FloorBox> floorBoxes(const Building& building) {
    std::vector<FloorBox> boxes;
    for (const Floor& floor : building.floors) {
        FloorBox box{&floor,
                     {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()},
                     {-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()},
                     0.0};
        for (const FloorPolygon& polygon : floor.polygons) {
            if (polygon.role != PolygonRole::Add) continue;
            for (const Vec2& p : polygon.points) {
                if (!isFinite(p)) continue;
                box.low = {std::min(box.low.x, p.x), std::min(box.low.y, p.y)};
                box.high = {std::max(box.high.x, p.x), std::max(box.high.y, p.y)};
            }
        }
        if (box.high.x > box.low.x && box.high.y > box.low.y) {
            box.area = (box.high.x - box.low.x) * (box.high.y - box.low.y);
            boxes.push_back(box);
        }
    }
    return boxes;
}

std::int64_t idNumber(const std::string& id) {
    const auto dash = id.rfind('-');
    return dash == std::string::npos ? 0 : std::stoll(id.substr(dash + 1));
}

}  // namespace

void synthesizeReferences(Building& building, const SurveyOptions& options) {
    if (options.count < 0) {
        throw std::invalid_argument("survey: the reference count must be >= 0, got " +
                                    std::to_string(options.count));
    }
    if (options.scansPerReference < 1) {
        throw std::invalid_argument("survey: scans per reference must be >= 1, got " +
                                    std::to_string(options.scansPerReference));
    }
    if (!std::isfinite(options.phoneHeight)) {
        throw std::invalid_argument("survey: the phone height must be a finite number");
    }
    checkModel(options.model);
    if (options.count == 0) return;

    const std::vector<FloorBox> boxes = floorBoxes(building);
    double totalArea = 0.0;
    for (const FloorBox& box : boxes) totalArea += box.area;
    if (boxes.empty()) {
        throw std::runtime_error("survey: building '" + building.id +
                                 "' has no floor with an add polygon to place references in");
    }

    SeededRandom random(options.seed);
    std::vector<ReferenceMeasurement> added;
    added.reserve(static_cast<std::size_t>(options.count));
    for (int n = 0; n < options.count; ++n) {
        const FloorBox* chosen = nullptr;
        Vec2 position;
        for (int attempt = 0; attempt < kAttemptsPerReference && chosen == nullptr; ++attempt) {
            double pick = random.uniform(0.0, totalArea);
            const FloorBox* box = &boxes.back();
            for (const FloorBox& candidate : boxes) {
                if (pick < candidate.area) {
                    box = &candidate;
                    break;
                }
                pick -= candidate.area;
            }
            const Vec2 p{random.uniform(box->low.x, box->high.x), random.uniform(box->low.y, box->high.y)};
            if (isSurveyWalkable(building, *box->floor, p)) {
                chosen = box;
                position = p;
            }
        }
        if (chosen == nullptr) {
            throw std::runtime_error("survey: found no walkable place in building '" + building.id +
                                     "' after " + std::to_string(kAttemptsPerReference) +
                                     " tries; check its add/remove polygons, rooms and walls");
        }
        ReferenceMeasurement ref;
        ref.id = makeUniqueId(building, "ref");
        ref.floor = chosen->floor->id;
        ref.position = {position.x, position.y, options.phoneHeight};
        const std::int64_t startMs = kReferenceSpacingMs * idNumber(ref.id);
        ref.timeMs = startMs;
        for (int s = 0; s < options.scansPerReference; ++s) {
            ref.scans.push_back(makeScan(building, building.accessPoints, ref.floor, ref.position,
                                         startMs + kScanSpacingMs * s, options.model, random));
        }
        // Added at once so that the next makeUniqueId sees this id; boxes point at floors, which
        // do not move when references grow.
        building.references.push_back(std::move(ref));
    }
}

void synthesizeWalkScans(const Building& building, ReferenceWalk& walk,
                         const std::vector<AccessPoint>& transmitters, const WalkSurveyOptions& options) {
    if (options.scanIntervalMs <= 0) {
        throw std::invalid_argument("survey: walk '" + walk.id + "': the scan interval must be > 0 ms");
    }
    if (findFloor(building, walk.floor) == nullptr) {
        throw std::invalid_argument("survey: walk '" + walk.id + "' is on floor '" + walk.floor +
                                    "', which is not a floor of building '" + building.id + "'");
    }
    checkModel(options.model);
    walk.scans.clear();
    if (walk.waypoints.empty()) return;
    SeededRandom random(options.seed);
    const std::int64_t first = walk.waypoints.front().timeMs;
    const std::int64_t last = walk.waypoints.back().timeMs;
    for (std::int64_t t = first; t <= last; t += options.scanIntervalMs) {
        const std::optional<Vec2> at = interpolateWalk(walk, t);
        if (!at) continue;
        walk.scans.push_back(makeScan(building, transmitters, walk.floor, Vec3{at->x, at->y, walk.phoneHeight},
                                      t, options.model, random));
    }
}

}  // namespace libfloor
