// SPDX-License-Identifier: GPL-3.0-or-later
#include <libfloor/plan/device_placement.hpp>

#include <libfloor/wifi/model_kind.hpp>
#include <libfloor/wifi/precomputed_predictions.hpp>
#include <libfloor/wifi/propagation_model.hpp>
#include <libfloor/wifi/wifi_environment.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

namespace libfloor {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr std::size_t kCandidateBlock = 64;  // access-point candidates predicted together
constexpr double kWallTopMarginM = 0.2;

struct Candidate {
    std::size_t floor = 0;
    Vec3 position;  // floor-local
};

double mountHeight(const Building& building, std::size_t floor, const PlacementOptions& o) {
    const double storey = building.floors[floor].height;
    if (o.mount == DeviceMount::Ceiling) return std::max(0.1, storey - o.ceilingGapM);
    return std::clamp(o.wallHeightM, 0.1, std::max(0.1, storey - kWallTopMarginM));
}

std::vector<Candidate> candidatesOf(const Building& building, const WifiEnvironment& environment, const AccuracyModel& model,
                                    const PlacementOptions& o) {
    std::vector<Candidate> out;
    for (std::size_t f = 0; f < building.floors.size(); ++f) {
        const double z = mountHeight(building, f, o);
        if (o.mount == DeviceMount::Ceiling) {
            if (f + 1 >= model.floorSampleStart.size()) continue;
            for (std::uint32_t s = model.floorSampleStart[f]; s < model.floorSampleStart[f + 1]; ++s) {
                const Vec2 c = model.centroid[model.sampleTriangle[s]];
                out.push_back({f, {c.x, c.y, z}});
            }
            continue;
        }
        for (const Wall& wall : building.floors[f].walls) {
            const double dx = wall.end.x - wall.start.x, dy = wall.end.y - wall.start.y;
            const double length = std::hypot(dx, dy);
            if (!(length > 0.0)) continue;
            const Vec2 along{dx / length, dy / length};
            const Vec2 normal{-along.y, along.x};
            const double offset = 0.5 * wall.thickness + o.wallOffsetM;
            const auto steps = static_cast<std::size_t>(std::max(1.0, std::floor(length / o.candidateSpacingM)));
            const double spacing = length / static_cast<double>(steps);
            for (std::size_t k = 0; k < steps; ++k) {
                const double s = (static_cast<double>(k) + 0.5) * spacing;
                for (const double side : {1.0, -1.0}) {
                    const Vec3 p{wall.start.x + along.x * s + normal.x * offset * side,
                                 wall.start.y + along.y * s + normal.y * offset * side, z};
                    if (environment.isInside(environment.toAbsolute(f, p))) out.push_back({f, p});
                }
            }
        }
    }
    return out;
}

TransmitterContribution beaconContribution(const AccuracyModel& model, const WifiEnvironment& environment,
                                           const Candidate& c, const PlacementOptions& o) {
    const Vec3 absolute = environment.toAbsolute(c.floor, c.position);
    return transmitterContribution(model, beaconField(model, static_cast<std::uint16_t>(c.floor), absolute,
                                                      o.beaconTxPowerDbm, 2.0));
}

std::vector<TransmitterContribution> accessPointContributions(const AccuracyModel& model,
                                                              const WifiEnvironment& environment,
                                                              const std::vector<Candidate>& candidates) {
    std::vector<PredictionPoint> points;
    points.reserve(model.vertex.size());
    for (std::size_t v = 0; v < model.vertex.size(); ++v)
        points.push_back({storeyOf(environment, model.vertexZ[v] + 0.01),
                          {model.vertex[v].x, model.vertex[v].y, model.vertexZ[v] + model.phoneHeight}});
    const AccuracyMapOptions& o = model.options;
    const double variance = o.scanSigmaDb * o.scanSigmaDb + o.modelSigmaDb * o.modelSigmaDb;
    std::vector<TransmitterContribution> out;
    for (std::size_t first = 0; first < candidates.size(); first += kCandidateBlock) {
        const std::size_t last = std::min(candidates.size(), first + kCandidateBlock);
        std::vector<AccessPointModel> models;
        for (std::size_t i = first; i < last; ++i) {
            AccessPointModel m;
            m.accessPointId = "candidate";
            m.kind = WifiModelKind::EmpiricLd;
            m.traits = traitsOf(WifiModelKind::EmpiricLd);
            m.everywhere = empiricParams(environment.toAbsolute(candidates[i].floor, candidates[i].position));
            models.push_back(std::move(m));
        }
        const std::vector<double> predicted = predictAtPoints(environment, models, points);
        for (std::size_t i = 0; i < models.size(); ++i) {
            TransmitterField field;
            field.detectionDbm = o.detectionDbm;
            field.rssi.assign(points.size(), kNaN);
            field.variance.assign(points.size(), variance);
            for (std::size_t p = 0; p < points.size(); ++p) field.rssi[p] = predicted[p * models.size() + i];
            out.push_back(transmitterContribution(model, field));
        }
    }
    return out;
}

std::string uniqueId(const std::set<std::string>& taken, const std::string& stem, int& counter) {
    for (;;) {
        std::string id = stem + std::to_string(++counter);
        if (!taken.count(id)) return id;
    }
}

Diagnostic info(std::string code, const Building& building, std::string pointer, std::string message, std::string hint) {
    Diagnostic d;
    d.severity = Severity::Info;
    d.code = std::move(code);
    d.elementId = building.id;
    d.pointer = std::move(pointer);
    d.message = std::move(message);
    d.hint = std::move(hint);
    return d;
}

}  // namespace

std::string checkPlacementOptions(const PlacementOptions& o) {
    if (o.beacons < 0 || o.beacons > 1000) return "the beacons to add must be between 0 and 1000";
    if (o.accessPoints < 0 || o.accessPoints > 1000) return "the access points to add must be between 0 and 1000";
    if (!std::isfinite(o.candidateSpacingM) || o.candidateSpacingM < 0.25 || o.candidateSpacingM > 100.0)
        return "the candidate spacing must be between 0.25 and 100 m";
    if (!std::isfinite(o.wallHeightM) || o.wallHeightM < 0.1 || o.wallHeightM > 20.0)
        return "the wall mounting height must be between 0.1 and 20 m";
    if (!std::isfinite(o.wallOffsetM) || o.wallOffsetM < 0.0 || o.wallOffsetM > 2.0)
        return "the offset from the wall must be between 0 and 2 m";
    if (!std::isfinite(o.ceilingGapM) || o.ceilingGapM < 0.0 || o.ceilingGapM > 5.0)
        return "the gap under the ceiling must be between 0 and 5 m";
    if (!std::isfinite(o.beaconTxPowerDbm) || o.beaconTxPowerDbm < -128.0 || o.beaconTxPowerDbm > 20.0)
        return "the beacon transmit power must be between -128 and 20 dBm";
    return {};
}

PlacementResult proposeDevices(const Building& building, const AccuracyModel& model, const PlacementOptions& options,
                               std::stop_token stop) {
    PlacementResult result;
    const auto cancelled = [&] { return result.cancelled = stop.stop_requested(); };
    result.before = evaluateAccuracy(model, {}, stop);
    if (cancelled()) return result;
    const WifiEnvironment environment(building);
    const std::vector<Candidate> candidates = candidatesOf(building, environment, model, options);
    std::set<std::string> taken;
    for (const AccessPoint& ap : building.accessPoints) taken.insert(ap.id);
    for (const Beacon& b : building.beacons) taken.insert(b.id);
    int beaconCounter = 0, accessPointCounter = 0;

    std::vector<TransmitterContribution> chosen;
    std::vector<double> p90(model.floorIds.size());
    for (std::size_t f = 0; f < p90.size(); ++f) p90[f] = result.before.floors[f].p90M;

    for (const bool beacon : {true, false}) {
        const int wanted = beacon ? options.beacons : options.accessPoints;
        if (wanted == 0) continue;
        std::vector<TransmitterContribution> contributions;
        if (beacon)
            for (const Candidate& c : candidates) contributions.push_back(beaconContribution(model, environment, c, options));
        else
            contributions = accessPointContributions(model, environment, candidates);
        (beacon ? result.beaconCandidates : result.accessPointCandidates) = candidates.size();
        const std::string kind = beacon ? "beacon" : "access point";
        if (candidates.empty()) {
            result.diagnostics.push_back(info("plan-no-candidates", building, "/floors",
                                              "there is no place to mount a " + kind + " on (no walls inside the building)",
                                              "use --mount ceiling, or draw the walls"));
            continue;
        }
        std::vector<bool> used(candidates.size(), false);
        for (int n = 0; n < wanted; ++n) {
            if (cancelled()) return result;
            double bestGain = 0.0, bestP90 = 0.0;
            std::size_t best = candidates.size();
            std::vector<TransmitterContribution> trial = chosen;
            for (std::size_t i = 0; i < candidates.size(); ++i) {
                if (used[i] || !contributions[i].heard()) continue;
                if (cancelled()) return result;
                const auto f = static_cast<std::uint16_t>(candidates[i].floor);
                trial.push_back(contributions[i]);
                const double after = evaluateFloorAccuracy(model, f, trial).floors[f].p90M;
                trial.pop_back();
                const double gain = p90[f] - after;
                if (gain > bestGain + 1e-9) {
                    bestGain = gain;
                    bestP90 = after;
                    best = i;
                }
            }
            if (best == candidates.size()) {
                result.diagnostics.push_back(info("plan-no-improvement", building, beacon ? "/beacons" : "/accessPoints",
                                                  "no further " + kind + " lowers any floor's p90 expected accuracy: " +
                                                      std::to_string(n) + " of " + std::to_string(wanted) + " proposed",
                                                  "none needed; --mount ceiling or the other device kind may still help"));
                break;
            }
            used[best] = true;
            ProposedDevice device;
            device.beacon = beacon;
            device.id = uniqueId(taken, beacon ? "proposed-beacon-" : "proposed-ap-", beacon ? beaconCounter : accessPointCounter);
            taken.insert(device.id);
            device.floor = candidates[best].floor;
            device.position = candidates[best].position;
            device.p90BeforeM = p90[device.floor];
            device.p90AfterM = bestP90;
            chosen.push_back(contributions[best]);
            result.devices.push_back(device);
            // An access point is heard through the slabs: every floor's p90 may have changed.
            const AccuracyMap now = evaluateAccuracy(model, chosen);
            for (std::size_t f = 0; f < p90.size(); ++f) p90[f] = now.floors[f].p90M;
        }
    }
    result.after = evaluateAccuracy(model, chosen, stop);
    cancelled();
    return result;
}

Building withProposedDevices(const Building& building, const std::vector<ProposedDevice>& devices,
                             const PlacementOptions& options) {
    Building out = building;
    for (const ProposedDevice& d : devices) {
        const std::string& floorId = building.floors[d.floor].id;
        if (d.beacon) {
            Beacon b;
            b.id = d.id;
            b.floor = floorId;
            b.position = d.position;
            b.txPower = options.beaconTxPowerDbm;
            b.proposed = true;
            out.beacons.push_back(std::move(b));
        } else {
            AccessPoint ap;
            ap.id = d.id;
            ap.floor = floorId;
            ap.position = d.position;
            ap.proposed = true;
            out.accessPoints.push_back(std::move(ap));
        }
    }
    return out;
}

}  // namespace libfloor
