// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/simulation/radio_synthesis.hpp>

#include <libfloor_rt/portable_math.hpp>
#include <libfloor_rt/sensors/angles.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace libfloor::rt {

namespace {

struct Receiver {
    double x, y, z;
    double headingRad;
};

Receiver receiverAt(const Trajectory& trajectory, double tS, double phoneHeightM) {
    const TrajectoryState s = trajectory.at(tS);
    return {s.position.x, s.position.y, s.position.z + phoneHeightM, s.headingRad};
}

double bodyShadow(const Receiver& r, double tx, double ty, double shadowDb) {
    const double towards = portable::atan2(ty - r.y, tx - r.x);
    return std::abs(angleDifference(r.headingRad, towards)) > 120.0 * kDegToRad ? shadowDb : 0.0;
}

int channelFrequency(const std::string& bssid) {
    std::uint32_t h = 2166136261u;
    for (char c : bssid) h = (h ^ static_cast<unsigned char>(c)) * 16777619u;
    static constexpr int kChannels[] = {2412, 2437, 2462};
    return kChannels[h % 3];
}

}  // namespace

std::size_t synthesizeWifi(const Trajectory& trajectory, const SimulationScene& scene, const RadioWorld& world,
                           const WifiSynthesisOptions& options, double endS, SimRandom& random, SensorEventLog& out) {
    if (scene.accessPoints.empty() || world.accessPoints.size() != scene.accessPoints.size() || !(options.scanMinIntervalS > 0.0) ||
        !(options.scanMaxIntervalS >= options.scanMinIntervalS))
        return 0;
    std::vector<int> frequencies;
    for (const SimAccessPoint& ap : scene.accessPoints)
        for (const std::string& bssid : ap.bssids) frequencies.push_back(channelFrequency(bssid));
    std::size_t scans = 0;
    double t = random.uniform(options.scanMinIntervalS, options.scanMaxIntervalS);
    while (t <= endS) {
        const Receiver r = receiverAt(trajectory, t, options.phoneHeightM);
        const std::int64_t tMs = static_cast<std::int64_t>(std::floor(t * 1000.0));
        WifiScanEvent scan{{tMs, std::nullopt}, {}};
        std::size_t bssidIndex = 0;
        for (std::size_t i = 0; i < scene.accessPoints.size(); ++i) {
            const SimAccessPoint& ap = scene.accessPoints[i];
            const RadioTransmitter& tx = world.accessPoints[i];
            const double mean = world.meanRssiDbm(tx, r.x, r.y, r.z) + bodyShadow(r, tx.x, tx.y, options.bodyShadowDb);
            const double fading = options.fastFadingSigmaDb * random.normal();
            for (const std::string& bssid : ap.bssids) {
                const double rssi = mean + fading + random.uniform(-1.0, 1.0) + options.phoneOffsetDb;
                const bool missed = random.chance(options.missProbability);
                const int frequency = frequencies[bssidIndex++];
                if (missed || rssi < options.sensitivityDbm) continue;
                scan.readings.push_back({bssid, static_cast<int>(std::lround(std::min(rssi, -1.0))), frequency, tMs});
            }
        }
        out.events.emplace_back(std::move(scan));
        ++scans;
        t += random.uniform(options.scanMinIntervalS, options.scanMaxIntervalS);
    }
    return scans;
}

std::size_t synthesizeBle(const Trajectory& trajectory, const SimulationScene& scene, const RadioWorld& world,
                          const BleSynthesisOptions& options, double endS, SimRandom& random, SensorEventLog& out) {
    if (scene.beacons.empty() || world.beacons.size() != scene.beacons.size() || !(options.advertisingIntervalS > 0.0)) return 0;
    std::vector<double> nextAdvertisement;
    for (std::size_t i = 0; i < scene.beacons.size(); ++i) nextAdvertisement.push_back(random.uniform(0.0, options.advertisingIntervalS));
    std::size_t heard = 0;
    // Advertisements in time order: the beacons' clocks are independent.
    while (true) {
        const auto next = std::min_element(nextAdvertisement.begin(), nextAdvertisement.end());
        const double t = *next;
        if (t > endS) break;
        const std::size_t i = static_cast<std::size_t>(next - nextAdvertisement.begin());
        const SimBeacon& b = scene.beacons[i];
        // Advertising jitter as BLE specifies it: 0-10 ms on top of the interval.
        *next += options.advertisingIntervalS + random.uniform(0.0, 0.01);
        const Receiver r = receiverAt(trajectory, t, options.phoneHeightM);
        const RadioTransmitter& tx = world.beacons[i];
        const double rssi = world.meanRssiDbm(tx, r.x, r.y, r.z) + bodyShadow(r, tx.x, tx.y, options.bodyShadowDb) +
                            options.fastFadingSigmaDb * random.normal();
        const bool received = random.chance(options.receptionProbability);
        if (!received || rssi < options.sensitivityDbm) continue;
        BleBeaconEvent e;
        e.time = {static_cast<std::int64_t>(std::floor(t * 1000.0)), std::nullopt};
        e.uuid = b.uuid;
        e.major = b.major;
        e.minor = b.minor;
        e.mac = b.mac;
        e.rssi = static_cast<int>(std::lround(std::min(rssi, -1.0)));
        e.txPower = static_cast<int>(std::lround(b.txPower));
        out.events.emplace_back(std::move(e));
        ++heard;
    }
    return heard;
}

}  // namespace libfloor::rt
