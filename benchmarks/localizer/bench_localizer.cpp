// SPDX-License-Identifier: GPL-3.0-or-later
// The particle filter's cost per update (thesis 5.4: several thousand particles on a phone):
// 1 000, 5 000 and 10 000 particles on a generated office building, every update a step with a
// gyroscope turn, the eCompass, activity, barometer and a Wi-Fi scan of 30 access points, on one
// thread and on every hardware thread; plus the same without Wi-Fi, and the filter's memory.
// Prints a table; timing is never asserted anywhere. `bench_localizer PARTICLES THREADS [UPDATES]`
// measures that one row only, over UPDATES updates (default 60): for a profiler.
#include <libfloor/bundle/map_build.hpp>
#include <libfloor/generate/building_generator.hpp>

#include <libfloor_rt/localizer/localizer_map.hpp>
#include <libfloor_rt/localizer/observation_likelihoods.hpp>
#include <libfloor_rt/localizer/particle_filter.hpp>
#include <libfloor_rt/map_bundle.hpp>

#include <sys/resource.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <thread>
#include <vector>

namespace {

using namespace libfloor::rt;
using Clock = std::chrono::steady_clock;

// CPU seconds of the whole process (every thread): what an update costs the phone's cores,
// whatever else the machine runs.
double processCpuSeconds() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

long peakRssKiB() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return usage.ru_maxrss;
}

// The 30 strongest predicted APs at a walkable point, as a scan with a little noise.
WifiObservation scanAt(const LocalizerMap& map, const NavMeshLocator& locator, double x, double y, double z, std::size_t aps) {
    WifiObservation scan;
    const auto at = locator.locate({x, y, z});
    if (!at) return scan;
    const NavTriangle& t = map.mesh.triangles[at->triangle];
    std::vector<std::pair<double, std::uint32_t>> values;
    for (std::uint32_t ap = 0; ap < map.meshPredictions.accessPointCount; ++ap) {
        double v = 0.0;
        for (int i = 0; i < 3; ++i) v += at->barycentric[i] * map.meshPredictions.at(t.v[i], ap);
        values.emplace_back(v, ap);
    }
    std::sort(values.begin(), values.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    values.resize(std::min(aps, values.size()));
    for (std::size_t k = 0; k < values.size(); ++k)
        scan.readings.push_back({values[k].second, values[k].first + ((k % 5) - 2.0), 1});
    std::sort(scan.readings.begin(), scan.readings.end(), [](const ApReading& a, const ApReading& b) { return a.apIndex < b.apIndex; });
    return scan;
}

struct Figures {
    double msPerUpdate = 0.0;
    double cpuMsPerUpdate = 0.0;  // CPU time of every thread
    std::size_t bytes = 0;
    int wifiUpdates = 0;  // measured updates whose scan passed the quality gate and was weighed
};

Figures measure(const LocalizerMap& map, const WifiObservation* scan, std::size_t particles, unsigned threads, int updates,
                bool floorEvidence = true) {
    LocalizerConfig config;
    config.particleCount = particles;
    config.threads = threads;
    config.useFloorEvidence = floorEvidence;
    ParticleFilter filter(map, config);
    filter.initializeUniform();
    constexpr int kWarmUp = 5;
    double seconds = 0.0, cpuSeconds = 0.0;
    int wifiUpdates = 0;
    for (int k = 0; k < kWarmUp + updates; ++k) {
        FilterObservations o;
        o.tMs = 550 * (k + 1);
        o.motion.step = true;
        o.motion.strength = 0.9;
        o.motion.headingChange = k % 8 == 0 ? 0.4 : 0.0;
        o.compassHeading = 0.0;
        o.activity = Activity::Walking;
        o.barometricAltitudeM = 0.0;
        o.wifi = scan;
        const auto t0 = Clock::now();
        const double cpu0 = processCpuSeconds();
        filter.update(o);
        if (k >= kWarmUp) {
            seconds += std::chrono::duration<double>(Clock::now() - t0).count();
            cpuSeconds += processCpuSeconds() - cpu0;
            wifiUpdates += filter.lastReport().wifiUsed ? 1 : 0;
        }
    }
    return {seconds * 1e3 / updates, cpuSeconds * 1e3 / updates, filter.workingSetBytes(), wifiUpdates};
}

}  // namespace

int main(int argc, char** argv) {
    std::size_t onlyParticles = 0;
    unsigned onlyThreads = 0;
    int updates = 60;
    if (argc >= 3) {
        onlyParticles = std::strtoul(argv[1], nullptr, 10);
        onlyThreads = static_cast<unsigned>(std::strtoul(argv[2], nullptr, 10));
    }
    if (argc == 4) updates = std::atoi(argv[3]);
    if (argc != 1 && (argc > 4 || argc == 2 || onlyParticles == 0 || onlyThreads == 0 || updates <= 0)) {
        std::fprintf(stderr, "usage: bench_localizer [PARTICLES THREADS [UPDATES]]\n");
        return 2;
    }
    libfloor::GeneratorOptions generator;
    generator.floors = 3;
    generator.width = 80.0;
    generator.depth = 60.0;
    generator.accessPoints = 90;
    const auto t0 = Clock::now();
    const libfloor::MapBuildResult built = libfloor::buildMapBundle(libfloor::generateBuilding(generator));
    if (!built.ok) {
        std::fprintf(stderr, "bench_localizer: the generated building did not compile\n");
        return 1;
    }
    MapBundle bundle;
    if (bundle.open(built.bundle) != Status::Ok) {
        std::fprintf(stderr, "bench_localizer: %s\n", bundle.detail().c_str());
        return 1;
    }
    const LocalizerMap map = localizerMapOf(bundle);
    const NavMeshLocator locator(map.mesh);
    // A point in the middle of the ground floor's hall.
    const WifiObservation scan = scanAt(map, locator, generator.width / 2.0, generator.depth / 2.0, map.floorElevations[0], 30);
    const unsigned hardware = std::max(1u, std::thread::hardware_concurrency());
    std::printf("building: generated, %d floors %.0f x %.0f m, %zu APs, mesh %zu triangles / %zu vertices (built in %.1f s)\n",
                generator.floors, generator.width, generator.depth, map.accessPointBssids.size(), map.mesh.triangles.size(),
                map.mesh.vertices.size(), std::chrono::duration<double>(Clock::now() - t0).count());
    const LocalizerConfig defaults;
    const double quality = wifiQuality(scan, defaults.wifiQualityMinDbm, defaults.wifiQualityMaxDbm);
    std::printf("scan: %zu visible APs, quality %.2f (the filter weighs scans from %.2f); every update is a step with a turn,"
                " compass, activity, barometer and this scan\n",
                scan.readings.size(), quality, defaults.wifiQualityCutoff);
    if (scan.readings.size() < 30 || quality < defaults.wifiQualityCutoff) {
        std::fprintf(stderr, "bench_localizer: the scan at the hall's centre would not be weighed (%zu APs, quality %.2f)\n",
                     scan.readings.size(), quality);
        return 1;
    }
    std::printf("hardware threads: %u; sizeof(Particle) = %zu B\n\n", hardware, sizeof(Particle));
    // The floor evidence (on by default) weighs every scan at every mesh vertex: its own column.
    // Each column: wall-clock ms per update / CPU ms per update (every thread of the process).
    std::printf("%10s  %8s  %20s  %26s  %20s  %14s\n", "particles", "threads", "Wi-Fi: wall / CPU ms", "no floor evidence: wall / CPU",
                "no Wi-Fi: wall / CPU", "filter memory");
    std::vector<std::size_t> particleCounts{1000u, 5000u, 10000u};
    std::vector<unsigned> threadCounts{1u, hardware};
    if (onlyParticles > 0) {
        particleCounts = {onlyParticles};
        threadCounts = {onlyThreads};
    }
    for (const std::size_t n : particleCounts) {
        for (const unsigned threads : threadCounts) {
            const Figures wifi = measure(map, &scan, n, threads, updates);
            const Figures withoutEvidence = measure(map, &scan, n, threads, updates, false);
            const Figures none = measure(map, nullptr, n, threads, updates);
            if (wifi.wifiUpdates != updates || withoutEvidence.wifiUpdates != updates) {
                std::fprintf(stderr, "bench_localizer: the filter weighed the scan in %d and %d of %d updates, not all\n",
                             wifi.wifiUpdates, withoutEvidence.wifiUpdates, updates);
                return 1;
            }
            std::printf("%10zu  %8u  %11.3f / %6.3f  %17.3f / %6.3f  %11.3f / %6.3f  %11.1f KiB\n", n, threads, wifi.msPerUpdate,
                        wifi.cpuMsPerUpdate, withoutEvidence.msPerUpdate, withoutEvidence.cpuMsPerUpdate, none.msPerUpdate,
                        none.cpuMsPerUpdate, static_cast<double>(wifi.bytes) / 1024.0);
            if (hardware == 1 && onlyParticles == 0) break;
        }
    }
    std::printf("\npeak resident set of the whole benchmark (map, bundle, filters): %.1f MiB\n", static_cast<double>(peakRssKiB()) / 1024.0);
    return 0;
}
