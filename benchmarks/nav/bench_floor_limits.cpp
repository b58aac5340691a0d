// SPDX-License-Identifier: GPL-3.0-or-later
// The figures behind docs/limits.md: what the walkable surface (and the navigation mesh) of one
// floor costs as its segments, wall overlaps and polygon points grow, and what the input-limit
// check itself costs. Run one layout per process, so that the peak RSS is that layout's:
//
//   bench_floor_limits crossing N   N walls of 1-4 m at random (seeded) on a 30 x 15 m floor
//   bench_floor_limits grid N       a 200 x 100 m office of 3 m rooms, wall lines cut into ~N pieces
//   bench_floor_limits mixed N K    grid N, plus crossing K in its corner (both limits at once)
//   bench_floor_limits outline N    a 100 m round floor polygon of N points, and one wall
//   bench_floor_limits build FILE   the whole map build with every limit lifted: stage times,
//                                   APs x prediction points, bundle bytes
//   bench_floor_limits FILE...      every floor of the floorplans (one building each)
//
// Each run gives up after 300 s (the stages' cooperative stop) and says so.
#include "common/process_memory.hpp"

#include <libfloor/bundle/map_build.hpp>
#include <libfloor/io/floorplan_json.hpp>
#include <libfloor/nav/nav_mesh.hpp>
#include <libfloor/nav/walkable_surface.hpp>
#include <libfloor/validate/input_limits.hpp>

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <mutex>
#include <numbers>
#include <random>
#include <string>
#include <thread>

namespace {

using Clock = std::chrono::steady_clock;
constexpr double kGiveUpSeconds = 300.0;

double secondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// Our own mapping to [0, 1): the standard distributions differ between library implementations.
double uniform(std::mt19937_64& random) { return static_cast<double>(random() >> 11) * 0x1.0p-53; }

libfloor::Floor plainFloor(double width, double depth) {
    libfloor::Floor floor;
    floor.id = "F0";
    libfloor::FloorPolygon outline;
    outline.id = "F0-outline";
    outline.points = {{0, 0}, {width, 0}, {width, depth}, {0, depth}};
    floor.polygons.push_back(outline);
    return floor;
}

libfloor::Wall wall(std::size_t index, libfloor::Vec2 start, libfloor::Vec2 end) {
    libfloor::Wall w;
    w.id = "w" + std::to_string(index);
    w.start = start;
    w.end = end;
    w.thickness = 0.1;
    return w;
}

libfloor::Building crossing(std::size_t count) {
    libfloor::Floor floor = plainFloor(30, 15);
    std::mt19937_64 random(42);
    for (std::size_t i = 0; i < count; ++i) {
        const libfloor::Vec2 a{0.5 + 29 * uniform(random), 0.5 + 14 * uniform(random)};
        const double heading = std::numbers::pi * uniform(random), length = 1 + 3 * uniform(random);
        const libfloor::Vec2 b{std::clamp(a.x + length * std::cos(heading), 0.1, 29.9), std::clamp(a.y + length * std::sin(heading), 0.1, 14.9)};
        floor.walls.push_back(wall(i, a, b));
    }
    libfloor::Building building;
    building.id = "crossing";
    building.floors.push_back(std::move(floor));
    return building;
}

libfloor::Building grid(std::size_t count) {
    constexpr double kWidth = 200, kDepth = 100, kRoom = 3;
    libfloor::Floor floor = plainFloor(kWidth, kDepth);
    const auto columns = static_cast<std::size_t>(kWidth / kRoom) + 1, rows = static_cast<std::size_t>(kDepth / kRoom) + 1;
    const double piece = (static_cast<double>(columns) * kDepth + static_cast<double>(rows) * kWidth) / static_cast<double>(count);
    const auto line = [&](libfloor::Vec2 from, libfloor::Vec2 to, double length) {
        const auto pieces = std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(length / piece)));
        for (std::size_t k = 0; k < pieces; ++k) {
            const double s = static_cast<double>(k) / static_cast<double>(pieces), t = static_cast<double>(k + 1) / static_cast<double>(pieces);
            floor.walls.push_back(wall(floor.walls.size(), {from.x + (to.x - from.x) * s, from.y + (to.y - from.y) * s},
                                       {from.x + (to.x - from.x) * t, from.y + (to.y - from.y) * t}));
        }
    };
    for (std::size_t c = 0; c < columns; ++c) line({kRoom * static_cast<double>(c), 0}, {kRoom * static_cast<double>(c), kDepth}, kDepth);
    for (std::size_t r = 0; r < rows; ++r) line({0, kRoom * static_cast<double>(r)}, {kWidth, kRoom * static_cast<double>(r)}, kWidth);
    libfloor::Building building;
    building.id = "grid";
    building.floors.push_back(std::move(floor));
    return building;
}

libfloor::Building mixed(std::size_t count, std::size_t crossingCount) {
    libfloor::Building building = grid(count - crossingCount);
    building.id = "mixed";
    libfloor::Floor& floor = building.floors[0];
    for (libfloor::Wall& w : crossing(crossingCount).floors[0].walls) {
        w.id = "c" + w.id;
        floor.walls.push_back(std::move(w));
    }
    return building;
}

libfloor::Building outline(std::size_t count) {
    libfloor::Floor floor;
    floor.id = "F0";
    libfloor::FloorPolygon round;
    round.id = "F0-outline";
    for (std::size_t i = 0; i < count; ++i) {
        const double angle = 2 * std::numbers::pi * static_cast<double>(i) / static_cast<double>(count);
        round.points.push_back({50 * std::cos(angle), 50 * std::sin(angle)});
    }
    floor.polygons.push_back(std::move(round));
    floor.walls.push_back(wall(0, {-20, 0}, {20, 0}));
    libfloor::Building building;
    building.id = "outline";
    building.floors.push_back(std::move(floor));
    return building;
}

// Requests the stop after kGiveUpSeconds unless finished first.
class GiveUp {
public:
    GiveUp()
        : m_thread([this](std::stop_token) {
              std::unique_lock lock(m_mutex);
              if (!m_done.wait_for(lock, std::chrono::duration<double>(kGiveUpSeconds), [this] { return m_finished; })) m_stop.request_stop();
          }) {}
    ~GiveUp() {
        {
            std::lock_guard lock(m_mutex);
            m_finished = true;
        }
        m_done.notify_all();
    }
    std::stop_token token() const { return m_stop.get_token(); }

private:
    std::stop_source m_stop;
    std::mutex m_mutex;
    std::condition_variable m_done;
    bool m_finished = false;
    std::jthread m_thread;
};

void measure(const std::string& name, const libfloor::Building& building) {
    for (const libfloor::Floor& floor : building.floors) {
        auto t0 = Clock::now();
        const libfloor::FloorSize size = libfloor::measureFloor(floor, SIZE_MAX);
        const double countSeconds = secondsSince(t0);
        std::size_t largest = 0;
        for (const auto& p : floor.polygons) largest = std::max(largest, p.points.size());
        for (const auto& r : floor.rooms) largest = std::max(largest, r.points.size());
        std::printf("%s floor %s: %zu segments (%zu walls, %zu polygon edges, %zu non-walkable room edges), %zu wall overlaps, largest polygon %zu points; counted in %.3f s\n",
                    name.c_str(), floor.id.c_str(), size.segments(), size.walls, size.polygonEdges, size.roomEdges, size.wallOverlaps,
                    largest, countSeconds);
    }
    auto t0 = Clock::now();
    const std::vector<libfloor::Diagnostic> refused = libfloor::checkInputLimits(building);
    std::printf("  input-limit check %.3f s: %zu errors%s%s\n", secondsSince(t0), refused.size(), refused.empty() ? "" : ", first: ",
                refused.empty() ? "" : refused.front().message.c_str());
    GiveUp giveUp;
    try {
        t0 = Clock::now();
        const libfloor::WalkableSurface surface = libfloor::computeWalkableSurface(building, {}, libfloor::WorkProgress({}, giveUp.token()));
        const double surfaceSeconds = secondsSince(t0);
        t0 = Clock::now();
        const libfloor::NavMesh mesh = libfloor::buildNavMesh(building, surface, {}, libfloor::WorkProgress({}, giveUp.token()));
        std::printf("  walkable surface %.2f s, nav mesh %.2f s (%zu triangles, %zu vertices), peak RSS %.0f MiB\n", surfaceSeconds,
                    secondsSince(t0), mesh.triangles.size(), mesh.vertices.size(), libfloor::bench::peakResidentMiB());
    } catch (const libfloor::WorkCancelled&) {
        std::printf("  gave up after %.0f s, peak RSS %.0f MiB\n", kGiveUpSeconds, libfloor::bench::peakResidentMiB());
    }
}

void measureBuild(const std::string& file) {
    const auto loaded = libfloor::loadFloorplan(file);
    if (!loaded.building) {
        std::printf("%s: could not be read\n", file.c_str());
        return;
    }
    libfloor::MapBuildOptions options;
    options.limits = {.maxSegmentsPerFloor = SIZE_MAX, .maxWallOverlapsPerFloor = SIZE_MAX, .maxPolygonPoints = SIZE_MAX,
                      .maxPredictionValues = SIZE_MAX, .maxBundleBytes = SIZE_MAX};
    GiveUp giveUp;
    std::string stage;  // the one running when the stop came (a cancelled result has no timings)
    const auto t0 = Clock::now();
    const libfloor::MapBuildResult result = libfloor::buildMapBundle(
        *loaded.building, options, [&](const libfloor::MapBuildProgress& p) { if (!p.intermediate) stage = p.stage; }, giveUp.token());
    const double seconds = secondsSince(t0);
    if (result.cancelled) {
        std::printf("%s: gave up after %.0f s in stage %s, peak RSS %.0f MiB\n", file.c_str(), seconds, stage.c_str(),
                    libfloor::bench::peakResidentMiB());
        return;
    }
    const libfloor::MapBuildCounts& c = result.counts;
    std::printf("%s: %s in %.1f s, peak RSS %.0f MiB; %zu modelled APs x %zu mesh vertices = %zu prediction values, bundle %zu bytes\n",
                file.c_str(), result.ok ? "built" : "failed", seconds, libfloor::bench::peakResidentMiB(), c.modelledAccessPoints,
                c.meshVertices, c.modelledAccessPoints * c.meshVertices, result.bundle.size());
    for (const libfloor::MapBuildStageTime& t : result.timings) std::printf("  %-18s %8.2f s\n", t.stage.c_str(), t.seconds);
    for (const libfloor::MapBuildChunkSize& chunk : result.chunks) std::printf("  %s %zu bytes\n", chunk.id.c_str(), chunk.bytes);
}

}  // namespace

int main(int argc, char** argv) {
    if (argc == 3 && std::string(argv[1]) == "crossing") {
        measure("crossing", crossing(std::stoul(argv[2])));
    } else if (argc == 3 && std::string(argv[1]) == "grid") {
        measure("grid", grid(std::stoul(argv[2])));
    } else if (argc == 4 && std::string(argv[1]) == "mixed") {
        measure("mixed", mixed(std::stoul(argv[2]), std::stoul(argv[3])));
    } else if (argc == 3 && std::string(argv[1]) == "build") {
        measureBuild(argv[2]);
    } else if (argc == 3 && std::string(argv[1]) == "outline") {
        measure("outline", outline(std::stoul(argv[2])));
    } else {
        for (int i = 1; i < argc; ++i) {
            const auto loaded = libfloor::loadFloorplan(argv[i]);
            if (loaded.building) measure(argv[i], *loaded.building);
            else std::printf("%s: could not be read\n", argv[i]);
        }
    }
    return 0;
}
