// SPDX-License-Identifier: GPL-3.0-or-later
// Map bundle: build time per stage and bundle size per chunk (compare thesis Tables 6.15/6.16:
// mesh a few hundred KiB for 8 500 m², a 20 cm grid up to 55 MiB), then what the phone pays to
// open it: BundleFile (mmap) + MapBundle::open time and the resident memory it adds.
//
//   bench_bundle            office, museum, generated 5 floors x 100 x 100 m (gs 25 cm and 20 cm)
//   bench_bundle quick      the two samples only
//   bench_bundle aps2300    generated 3 floors x 150 x 130 m with 2300 APs, default options: the
//                           bundle now against the same bundle with format 1.1's predictions (three
//                           bytes a value, every value above the threshold); ~2.5 min on 2 cores
#include "common/process_memory.hpp"

#include <libfloor/bundle/map_build.hpp>
#include <libfloor/generate/building_generator.hpp>
#include <libfloor/io/atomic_file.hpp>
#include <libfloor/io/floorplan_json.hpp>

#include <libfloor_rt/bundle_reader.hpp>
#include <libfloor_rt/map_bundle.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

using libfloor::bench::processStatusMiB;

double kib(std::size_t bytes) { return static_cast<double>(bytes) / 1024.0; }

void measureOpen(const std::string& path) {
    // Open repeatedly: the first run pays the page faults, the median is the warm figure.
    std::vector<double> times;
    double rssAdded = 0.0;
    for (int run = 0; run < 7; ++run) {
        const double rssBefore = processStatusMiB("VmRSS:");
        const auto t0 = Clock::now();
        libfloor::rt::BundleFile file;
        libfloor::rt::MapBundle bundle;
        if (file.open(path) != libfloor::rt::Status::Ok || bundle.open(file.bytes()) != libfloor::rt::Status::Ok) {
            std::printf("  open FAILED: %s\n", bundle.detail().c_str());
            return;
        }
        times.push_back(secondsSince(t0));
        if (run == 0) rssAdded = processStatusMiB("VmRSS:") - rssBefore;
    }
    // The container alone (header, table and every chunk's CRC-32), to tell checksums from decoding.
    std::vector<double> containerTimes;
    libfloor::rt::BundleFile file;
    if (file.open(path) != libfloor::rt::Status::Ok) return;
    for (int run = 0; run < 7; ++run) {
        const auto t0 = Clock::now();
        libfloor::rt::BundleReader reader;
        if (reader.open(file.bytes()) != libfloor::rt::Status::Ok) return;
        containerTimes.push_back(secondsSince(t0));
    }
    std::sort(containerTimes.begin(), containerTimes.end());
    const double first = times.front();
    std::sort(times.begin(), times.end());
    std::printf("  runtime open (mmap + checksums + decode): first %.2f ms, median %.2f ms (container checks alone %.2f ms); "
                "resident memory added %.1f MiB\n",
                first * 1e3, times[times.size() / 2] * 1e3, containerTimes[containerTimes.size() / 2] * 1e3, rssAdded);
}

void measure(const std::string& name, const libfloor::Building& building, const libfloor::MapBuildOptions& options) {
    const auto t0 = Clock::now();
    const libfloor::MapBuildResult result = libfloor::buildMapBundle(building, options);
    const double total = secondsSince(t0);
    if (!result.ok) {
        std::printf("%s: build FAILED\n", name.c_str());
        for (const auto& d : result.diagnostics)
            if (d.severity == libfloor::Severity::Error) std::printf("  %s\n", d.message.c_str());
        return;
    }
    const auto& c = result.counts;
    std::printf("%s: gs %.2f m, %zu floors, build %.2f s, bundle %.1f KiB, peak RSS so far %.1f MiB\n", name.c_str(),
                options.gridSpacing, c.floors, total, kib(result.bundle.size()), processStatusMiB("VmHWM:"));
    std::printf("  stages:");
    for (const auto& t : result.timings) std::printf(" %s %.3f s;", t.stage.c_str(), t.seconds);
    std::printf("\n  chunks:");
    for (const auto& chunk : result.chunks) std::printf(" %s %.1f KiB;", chunk.id.c_str(), kib(chunk.bytes));
    std::printf("\n  mesh %zu triangles / %zu vertices; grid %zu vertices / %zu edges; %zu of %zu APs modelled%s; "
                "%zu mesh + %zu grid prediction values\n",
                c.meshTriangles, c.meshVertices, c.gridVertices, c.gridEdges, c.modelledAccessPoints, c.accessPoints,
                c.fitted ? " (fitted)" : "", c.meshPredictions, c.gridPredictions);
    for (const auto& chunk : result.chunks) {
        if (chunk.id == "NMSH" && c.meshTriangles > 0)
            std::printf("  NMSH %.1f B per triangle; ", static_cast<double>(chunk.bytes) / static_cast<double>(c.meshTriangles));
        if (chunk.id == "NGRD" && c.gridVertices > 0)
            std::printf("NGRD %.1f B per grid vertex; ", static_cast<double>(chunk.bytes) / static_cast<double>(c.gridVertices));
        if (chunk.id == "WPGV" && c.gridVertices > 0)
            std::printf("WPGV %.1f B per grid vertex", static_cast<double>(chunk.bytes) / static_cast<double>(c.gridVertices));
    }
    std::printf("\n");

    const std::filesystem::path path = std::filesystem::temp_directory_path() / ("bench_bundle-" + name + ".floorbundle");
    const std::string_view bytes(reinterpret_cast<const char*>(result.bundle.data()), result.bundle.size());
    if (!libfloor::writeFileAtomically(path.string(), bytes)) {
        std::printf("  cannot write %s\n", path.string().c_str());
        return;
    }
    measureOpen(path.string());
    std::filesystem::remove(path);
}

// Payload bytes of a format-1.1 WPMV chunk (layout version 1: header, uint32 point starts,
// uint16 indices, int8 values, empty strings; 8-byte aligned sections) for these counts.
std::size_t formatOnePredictionBytes(std::size_t points, std::size_t values) {
    auto align8 = [](std::size_t n) { return (n + 7) / 8 * 8; };
    std::size_t at = align8(8 + 5 * 16);
    at = align8(at + 16);
    at = align8(at + 4 * (points + 1));
    at = align8(at + 2 * values);
    return align8(at + values);
}

void measureManyAccessPoints() {
    libfloor::GeneratorOptions generator;
    generator.floors = 3;
    generator.width = 150.0;
    generator.depth = 130.0;
    generator.accessPoints = 2300;
    const libfloor::Building building = libfloor::generateBuilding(generator);
    libfloor::MapBuildOptions budgeted;  // the default keeps every value; the phone-sized option
    budgeted.predictionBudgetBytes = std::size_t{12} << 20;
    const auto t0 = Clock::now();
    const libfloor::MapBuildResult result = libfloor::buildMapBundle(building, budgeted);
    const double seconds = secondsSince(t0);
    if (!result.ok) {
        std::printf("generated-3x150x130-2300aps: build FAILED\n");
        return;
    }
    const auto& c = result.counts;
    std::size_t wpmv = 0;
    for (const auto& chunk : result.chunks)
        if (chunk.id == "WPMV") wpmv = chunk.bytes;
    const std::size_t oldWpmv = formatOnePredictionBytes(c.meshVertices, c.meshPredictionsAboveThreshold);
    // The other chunks are the same bytes (META one build parameter longer); payloads are 64-byte aligned.
    const std::size_t oldTotal = result.bundle.size() - wpmv + oldWpmv;
    auto mib = [](std::size_t bytes) { return static_cast<double>(bytes) / 1048576.0; };
    std::printf("generated-3x150x130-2300aps: %zu mesh vertices, %zu APs, build %.1f s, peak RSS %.0f MiB\n", c.meshVertices,
                c.accessPoints, seconds, processStatusMiB("VmHWM:"));
    std::printf("  chunks:");
    for (const auto& chunk : result.chunks) std::printf(" %s %.1f KiB;", chunk.id.c_str(), kib(chunk.bytes));
    std::printf("\n  %-44s %12s %10s %10s %14s\n", "", "bundle", "WPMV", "values", "WPMV B/value");
    std::printf("  %-44s %8.2f MiB %6.2f MiB %10zu %14.2f\n", "old: format 1.1 predictions, threshold only", mib(oldTotal),
                mib(oldWpmv), c.meshPredictionsAboveThreshold,
                static_cast<double>(oldWpmv) / static_cast<double>(std::max<std::size_t>(1, c.meshPredictionsAboveThreshold)));
    std::printf("  %-44s %8.2f MiB %6.2f MiB %10zu %14.2f\n", "new: compact rows within the 12 MiB budget", mib(result.bundle.size()),
                mib(wpmv), c.meshPredictions,
                static_cast<double>(wpmv) / static_cast<double>(std::max<std::size_t>(1, c.meshPredictions)));
    std::printf("  cap per vertex: %zu strongest APs (0: none needed); the old default also wrote the grid (NGRD, WPGV), "
                "now off by default\n",
                c.meshMaxPerPoint);
}

libfloor::Building sample(const char* relative) {
    auto loaded = libfloor::loadFloorplan(std::string(FLOOR_SOURCE_DIR) + "/" + relative);
    if (!loaded.building) {
        std::fprintf(stderr, "cannot load %s\n", relative);
        std::exit(1);
    }
    return std::move(*loaded.building);
}

}  // namespace

int main(int argc, char** argv) {
    if (argc > 1 && std::string(argv[1]) == "aps2300") {
        measureManyAccessPoints();
        return 0;
    }
    const bool quick = argc > 1 && std::string(argv[1]) == "quick";
    // With the grid (off by default since format 2.0): these rows measure it too.
    libfloor::MapBuildOptions defaults;
    defaults.includeGrid = true;
    measure("office", sample("samples/office/office.floorplan.json"), defaults);
    measure("museum", sample("samples/museum/museum.floorplan.json"), defaults);
    if (quick) return 0;

    libfloor::GeneratorOptions generator;  // 5 floors, 100 x 100 m, 50 APs with known positions
    libfloor::Building generated = libfloor::generateBuilding(generator);
    libfloor::SurveyOptions survey;
    survey.count = 250;
    libfloor::synthesizeReferences(generated, survey);
    measure("generated-5x100x100", generated, defaults);
    libfloor::MapBuildOptions fine = defaults;
    fine.gridSpacing = 0.20;
    measure("generated-5x100x100", generated, fine);
    return 0;
}
