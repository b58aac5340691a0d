// SPDX-License-Identifier: GPL-3.0-or-later
// The real ILC site 1 (../shared/data/msilc-site1): five floors, 80 walks on F1 and F2.
#include <libfloor/import/ilc_import.hpp>
#include <libfloor/validate/validate.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <map>
#include <set>

namespace libfloor {
namespace {

namespace fs = std::filesystem;

const std::string kSite1 = FLOOR_SHARED_DIR "/data/msilc-site1";

bool insideRing(Vec2 p, const std::vector<Vec2>& ring) {
    bool inside = false;
    for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
        const Vec2 a = ring[i];
        const Vec2 b = ring[j];
        if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) inside = !inside;
    }
    return inside;
}

double distanceToRing(Vec2 p, const std::vector<Vec2>& ring) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
        const Vec2 a = ring[j];
        const Vec2 ab = ring[i] - a;
        const double t = std::clamp(dot(p - a, ab) / std::max(dot(ab, ab), 1e-300), 0.0, 1.0);
        best = std::min(best, distance(p, a + ab * t));
    }
    return best;
}

// Inside the walkable area: inside an Add polygon and not inside a Remove one (even-odd).
bool insideOutline(Vec2 p, const Floor& floor) {
    bool inside = false;
    for (const FloorPolygon& polygon : floor.polygons) {
        if (insideRing(p, polygon.points)) inside = polygon.role == PolygonRole::Add;
    }
    return inside;
}

double distanceToOutline(Vec2 p, const Floor& floor) {
    double best = std::numeric_limits<double>::infinity();
    for (const FloorPolygon& polygon : floor.polygons) best = std::min(best, distanceToRing(p, polygon.points));
    return best;
}

std::vector<std::string> walkFiles(const std::string& floor) {
    std::vector<std::string> files;
    for (const auto& entry : fs::directory_iterator(kSite1 + "/" + floor + "/path_data_files")) {
        if (entry.path().extension() == ".txt") files.push_back(entry.path().string());
    }
    std::sort(files.begin(), files.end());
    return files;
}

TEST(IlcSite1, ImportsAllFloorsAndPlacesEveryWaypointInTheCorridors) {
    if (!fs::exists(kSite1 + "/F1/geojson_map.json")) GTEST_SKIP() << "real data not present: " << kSite1;
    const auto start = std::chrono::steady_clock::now();
    std::vector<std::string> floors;
    for (const char* name : {"B1", "F1", "F2", "F3", "F4"}) floors.push_back(kSite1 + "/" + name);
    const ImportResult layout = importIlcLayout(floors);
    for (const Diagnostic& d : layout.diagnostics) ADD_FAILURE() << d.code << ": " << d.message;
    ASSERT_TRUE(layout.building);
    std::vector<std::string> walks = walkFiles("F1");
    const std::vector<std::string> f2 = walkFiles("F2");
    walks.insert(walks.end(), f2.begin(), f2.end());
    const ImportResult r = importIlcWalks(*layout.building, walks);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ASSERT_TRUE(r.building);
    EXPECT_FALSE(hasErrors(r.diagnostics));
    std::size_t skippedWarnings = 0, staleNotes = 0;
    for (const Diagnostic& d : r.diagnostics) {
        if (d.code == "ilc-walk-skipped-lines") ++skippedWarnings;
        else if (d.code == "ilc-walk-stale-readings" && d.severity == Severity::Info) ++staleNotes;
        else ADD_FAILURE() << d.code << ": " << d.message;
    }
    // Every walk's scans list cached readings heard seconds before (more than half of them).
    EXPECT_EQ(staleNotes, walks.size());
    const Building& b = *r.building;
    EXPECT_EQ(b.name, "msilc-site1");

    ASSERT_EQ(b.floors.size(), 5u);
    const std::vector<std::pair<std::string, double>> expected{{"B1", -5.0}, {"F1", 0.0}, {"F2", 5.0}, {"F3", 10.0}, {"F4", 15.0}};
    std::size_t rooms = 0, walls = 0;
    for (std::size_t i = 0; i < expected.size(); ++i) {
        EXPECT_EQ(b.floors[i].id, expected[i].first);
        EXPECT_DOUBLE_EQ(b.floors[i].elevation, expected[i].second);
        EXPECT_FALSE(b.floors[i].polygons.empty());
        EXPECT_FALSE(b.floors[i].rooms.empty());
        rooms += b.floors[i].rooms.size();
        walls += b.floors[i].walls.size();
    }
    EXPECT_EQ(b.floors[1].rooms.size(), 172u);  // every feature but the outline
    EXPECT_EQ(b.floors[0].rooms.size(), 711u);
    // The floor images were drawn at the outline's extent.
    const Floor& f1 = b.floors[1];
    EXPECT_NEAR(f1.background->width, 239.81749314504376, 1e-9);
    EXPECT_EQ(f1.background->position, Vec2{});

    ASSERT_EQ(b.walks.size(), 80u);
    std::size_t waypoints = 0, outside = 0, inUnits = 0, inUnitsDeep = 0, scans = 0, readings = 0;
    std::set<std::string> bssids;
    constexpr double kOutlineTolerance = 0.05;  // metres
    constexpr double kUnitTolerance = 0.1;      // a waypoint may touch a shop front
    for (const ReferenceWalk& walk : b.walks) {
        const Floor* floor = findFloor(b, walk.floor);
        ASSERT_NE(floor, nullptr);
        for (const Waypoint& w : walk.waypoints) {
            ++waypoints;
            if (!insideOutline(w.position, *floor) && distanceToOutline(w.position, *floor) > kOutlineTolerance) {
                ++outside;
                ADD_FAILURE() << walk.id << " waypoint at t=" << w.timeMs << " (" << w.position.x << ", " << w.position.y
                              << ") is outside floor " << floor->id;
            }
            for (const Room& room : floor->rooms) {
                if (!insideRing(w.position, room.points)) continue;
                ++inUnits;
                if (distanceToRing(w.position, room.points) > kUnitTolerance) {
                    ++inUnitsDeep;
                    ADD_FAILURE() << walk.id << " waypoint at t=" << w.timeMs << " is inside unit " << room.id << " ("
                                  << room.name << ")";
                }
            }
        }
        scans += walk.scans.size();
        for (const WifiScan& scan : walk.scans) {
            readings += scan.readings.size();
            for (const WifiReading& reading : scan.readings) bssids.insert(reading.bssid);
        }
    }
    EXPECT_EQ(waypoints, 569u);
    EXPECT_EQ(outside, 0u);
    EXPECT_EQ(inUnitsDeep, 0u);

    const std::vector<Diagnostic> validation = validateBuilding(b);
    for (const Diagnostic& d : validation) {
        if (d.severity == Severity::Error) ADD_FAILURE() << d.code << " " << d.elementId << ": " << d.message;
    }
    std::map<std::string, int> codes;
    for (const Diagnostic& d : validation) ++codes[std::string(toString(d.severity)) + " " + d.code];
    for (const auto& [code, count] : codes) std::cout << "validation: " << count << " x " << code << "\n";
    std::cout << "site1: " << b.floors.size() << " floors, " << rooms << " rooms, " << walls << " walls, " << b.walks.size()
              << " walks, " << waypoints << " waypoints (" << inUnits << " within " << kUnitTolerance
              << " m inside a unit edge), " << scans << " Wi-Fi scans, " << readings << " readings, " << bssids.size()
              << " BSSIDs, " << skippedWarnings << " walks with skipped lines; import " << seconds << " s\n";
}

}  // namespace
}  // namespace libfloor
