// SPDX-License-Identifier: GPL-3.0-or-later
#include <libfloor/import/ilc_import.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace libfloor {
namespace {

namespace fs = std::filesystem;

const std::string kSite = FLOOR_SOURCE_DIR "/tests/data/ilc/site";
const std::string kDamaged = kSite + "/F1/path_data_files/walk_damaged.txt";
const std::string kB1Walk = kSite + "/B1/path_data_files/walk_b1.txt";
constexpr double kTolerance = 1e-6;

Building fixtureLayout() {
    ImportResult layout = importIlcLayout({kSite + "/B1", kSite + "/F1"});
    EXPECT_TRUE(layout.building);
    return layout.building ? *layout.building : Building{};
}

std::vector<const Diagnostic*> withCode(const std::vector<Diagnostic>& diagnostics, const std::string& code) {
    std::vector<const Diagnostic*> found;
    for (const Diagnostic& d : diagnostics) {
        if (d.code == code) found.push_back(&d);
    }
    return found;
}

// A fresh scratch folder `dir` and the path of `name` in it.
fs::path scratchFile(const std::string& dir, const std::string& name) {
    const fs::path folder = fs::path(FLOOR_BINARY_DIR) / "test-scratch" / "import" / dir;
    fs::remove_all(folder);
    fs::create_directories(folder);
    return folder / name;
}

TEST(IlcWalkImport, AddsWalksWithScansAndTheFloorShift) {
    IlcWalkOptions options;
    options.phoneHeight = 1.35;
    const ImportResult r = importIlcWalks(fixtureLayout(), {kDamaged, kB1Walk}, options);
    ASSERT_TRUE(r.building);
    EXPECT_FALSE(hasErrors(r.diagnostics));
    const auto& walks = r.building->walks;
    ASSERT_EQ(walks.size(), 2u);

    const ReferenceWalk& f1 = walks[0];
    EXPECT_EQ(f1.id, "walk-walk_damaged");
    EXPECT_EQ(f1.floor, "F1");
    EXPECT_DOUBLE_EQ(f1.phoneHeight, 1.35);
    ASSERT_EQ(f1.waypoints.size(), 2u);
    EXPECT_EQ(f1.waypoints[0].timeMs, 1700000000000);
    EXPECT_EQ(f1.waypoints[0].position, (Vec2{10.0, 50.0}));  // F1 is the building frame
    ASSERT_EQ(f1.scans.size(), 2u);
    EXPECT_EQ(f1.scans[0].timeMs, 1700000001000);
    ASSERT_EQ(f1.scans[0].readings.size(), 3u);
    EXPECT_EQ(f1.scans[0].readings[0], (WifiReading{"aa:bb:cc:00:00:01", -50.0, 2412}));
    EXPECT_EQ(f1.scans[0].readings[2].bssid, "aa:bb:cc:00:00:03");

    // B1's waypoints are in B1's own ILC frame: moved by B1's offset.
    const ReferenceWalk& b1 = walks[1];
    EXPECT_EQ(b1.floor, "B1");
    ASSERT_EQ(b1.waypoints.size(), 2u);
    EXPECT_NEAR(b1.waypoints[0].position.x, 24.281030154342066, kTolerance);
    EXPECT_NEAR(b1.waypoints[0].position.y, 16.131913559456706, kTolerance);

    const auto skipped = withCode(r.diagnostics, "ilc-walk-skipped-lines");
    ASSERT_EQ(skipped.size(), 1u);
    EXPECT_EQ(skipped[0]->severity, Severity::Warning);
    EXPECT_EQ(skipped[0]->elementId, "walk-walk_damaged");
    EXPECT_EQ(skipped[0]->line, 16);
    EXPECT_NE(skipped[0]->message.find("walk_damaged.txt"), std::string::npos);
    EXPECT_NE(skipped[0]->message.find("5 of 26 lines skipped"), std::string::npos);
    EXPECT_NE(skipped[0]->message.find("run-together: 1"), std::string::npos);
    EXPECT_EQ(withCode(r.diagnostics, "ilc-walk-split-lines").size(), 1u);
}

TEST(IlcWalkImport, BadFilesAreErrorsNamingTheFileAndTheRestIsKept) {
    const fs::path dir = fs::path(FLOOR_BINARY_DIR) / "test-scratch" / "import" / "walks";
    fs::remove_all(dir);
    fs::create_directories(dir);
    const fs::path unknownFloor = dir / "walk_f9.txt";
    std::ofstream(unknownFloor) << "#\tFloorName:F9\n1700000000000\tTYPE_WAYPOINT\t1\t1\n"
                                   "1700000000000\tTYPE_WIFI\ta\t01:02:03:04:05:06\t-50\t2412\t1700000000000\n";
    const fs::path noFloor = dir / "walk_nofloor.txt";
    std::ofstream(noFloor) << "1700000000000\tTYPE_WAYPOINT\t1\t1\n";
    const fs::path noWifi = dir / "walk_nowifi.txt";
    std::ofstream(noWifi) << "#\tFloorName:F1\n1700000000000\tTYPE_WAYPOINT\t1\t1\n";
    const std::string empty = kSite + "/F1/path_data_files/walk_empty.txt";
    const std::string missing = (dir / "walk_missing.txt").string();

    const ImportResult r = importIlcWalks(fixtureLayout(), {empty, missing, unknownFloor.string(), noFloor.string(),
                                                            noWifi.string(), kDamaged, kDamaged});
    ASSERT_TRUE(r.building);
    ASSERT_EQ(r.building->walks.size(), 1u);
    EXPECT_EQ(r.building->walks[0].id, "walk-walk_damaged");
    const auto io = withCode(r.diagnostics, "io");
    ASSERT_EQ(io.size(), 2u);
    EXPECT_NE(io[0]->message.find("walk_empty.txt"), std::string::npos);
    EXPECT_NE(io[1]->message.find("walk_missing.txt"), std::string::npos);
    const auto floor = withCode(r.diagnostics, "ilc-walk-floor");
    ASSERT_EQ(floor.size(), 2u);
    EXPECT_NE(floor[0]->message.find("walk_f9.txt"), std::string::npos);
    EXPECT_NE(floor[0]->message.find("'F9'"), std::string::npos);
    EXPECT_EQ(floor[0]->elementId, "walk-walk_f9");
    EXPECT_NE(floor[1]->message.find("walk_nofloor.txt"), std::string::npos);
    EXPECT_EQ(withCode(r.diagnostics, "ilc-walk-no-wifi").size(), 1u);
    EXPECT_EQ(withCode(r.diagnostics, "duplicate-id").size(), 1u);
    EXPECT_TRUE(hasErrors(r.diagnostics));

    IlcWalkOptions keep;
    keep.keepWalksWithoutWifi = true;
    const ImportResult kept = importIlcWalks(fixtureLayout(), {noWifi.string()}, keep);
    ASSERT_EQ(kept.building->walks.size(), 1u);
    EXPECT_TRUE(kept.building->walks[0].scans.empty());
}

TEST(IlcWalkImport, SortsWaypointsThatAreOutOfOrder) {
    const fs::path dir = fs::path(FLOOR_BINARY_DIR) / "test-scratch" / "import" / "unsorted";
    fs::remove_all(dir);
    fs::create_directories(dir);
    const fs::path file = dir / "walk_unsorted.txt";
    std::ofstream(file) << "#\tFloorName:F1\n1700000000500\tTYPE_WAYPOINT\t2\t2\n1700000000000\tTYPE_WAYPOINT\t1\t1\n"
                           "1700000000000\tTYPE_WIFI\ta\t01:02:03:04:05:06\t-50\t2412\t1700000000000\n";
    const ImportResult r = importIlcWalks(fixtureLayout(), {file.string()});
    ASSERT_EQ(r.building->walks.size(), 1u);
    EXPECT_EQ(r.building->walks[0].waypoints[0].timeMs, 1700000000000);
    EXPECT_EQ(withCode(r.diagnostics, "ilc-walk-unsorted").size(), 1u);
}

TEST(IlcWalkImport, ReadingsAtLastSeenSitWhenTheyWereHeardAndCachedCopiesAreDropped) {
    const fs::path file = scratchFile("last-seen", "walk_cached.txt");
    // Scan 1 at 10 000 ms: AP 1 fresh, AP 2 heard 2.4 s before. Scan 2 at 13 000 ms lists AP 2's
    // cached reading again (same last-seen) and AP 1 freshly; one AP 3 line has no last-seen.
    std::ofstream(file) << "#\tFloorName:F1\n"
                           "1700000000000\tTYPE_WAYPOINT\t1\t1\n1700000020000\tTYPE_WAYPOINT\t21\t1\n"
                           "1700000010000\tTYPE_WIFI\ta\t01:00:00:00:00:01\t-50\t2412\t1700000010000\n"
                           "1700000010000\tTYPE_WIFI\tb\t01:00:00:00:00:02\t-70\t2412\t1700000007600\n"
                           "1700000013000\tTYPE_WIFI\ta\t01:00:00:00:00:01\t-55\t2412\t1700000012900\n"
                           "1700000013000\tTYPE_WIFI\tb\t01:00:00:00:00:02\t-70\t2412\t1700000007600\n"
                           "1700000013000\tTYPE_WIFI\tc\t01:00:00:00:00:03\t-80\t2412\t0\n";
    IlcWalkOptions options;
    options.readingsAtLastSeen = true;
    const ImportResult r = importIlcWalks(fixtureLayout(), {file.string()}, options);
    ASSERT_TRUE(r.building);
    ASSERT_EQ(r.building->walks.size(), 1u);
    const std::vector<WifiScan>& scans = r.building->walks[0].scans;
    // Bins of 1 s ending at the scan's time: AP 2 at 10 000 - 2 000 = 8 000 ms (heard 7 600).
    ASSERT_EQ(scans.size(), 3u);
    EXPECT_EQ(scans[0].timeMs, 1700000008000);
    ASSERT_EQ(scans[0].readings.size(), 1u);
    EXPECT_EQ(scans[0].readings[0], (WifiReading{"01:00:00:00:00:02", -70.0, 2412}));
    EXPECT_EQ(scans[1].timeMs, 1700000010000);
    ASSERT_EQ(scans[1].readings.size(), 1u);
    EXPECT_EQ(scans[1].readings[0].bssid, "01:00:00:00:00:01");
    // Scan 2: AP 1 heard 100 ms before (same bin), AP 3 without last-seen at the scan's time, and
    // AP 2's cached copy gone.
    EXPECT_EQ(scans[2].timeMs, 1700000013000);
    ASSERT_EQ(scans[2].readings.size(), 2u);
    EXPECT_EQ(scans[2].readings[0], (WifiReading{"01:00:00:00:00:01", -55.0, 2412}));
    EXPECT_EQ(scans[2].readings[1].bssid, "01:00:00:00:00:03");
}

TEST(IlcWalkImport, ReadingsHeardLongBeforeTheirScanAreDroppedAsCachedCopies) {
    const fs::path file = scratchFile("stale", "walk_stale.txt");
    // Scan 1 at 10 000 ms: AP 1 heard 1.5 s before (fresh), AP 2 2.4 s before (cached). Scan 2 at
    // 13 000 ms: AP 1 fresh, AP 2's cached copy again, AP 3 without a last-seen time.
    std::ofstream(file) << "#\tFloorName:F1\n"
                           "1700000000000\tTYPE_WAYPOINT\t1\t1\n1700000020000\tTYPE_WAYPOINT\t21\t1\n"
                           "1700000010000\tTYPE_WIFI\ta\t01:00:00:00:00:01\t-50\t2412\t1700000008500\n"
                           "1700000010000\tTYPE_WIFI\tb\t01:00:00:00:00:02\t-70\t2412\t1700000007600\n"
                           "1700000013000\tTYPE_WIFI\ta\t01:00:00:00:00:01\t-55\t2412\t1700000012900\n"
                           "1700000013000\tTYPE_WIFI\tb\t01:00:00:00:00:02\t-70\t2412\t1700000007600\n"
                           "1700000013000\tTYPE_WIFI\tc\t01:00:00:00:00:03\t-80\t2412\t0\n";
    // The default: readings at their scan's time, those heard more than 2 s before dropped.
    const ImportResult r = importIlcWalks(fixtureLayout(), {file.string()});
    ASSERT_TRUE(r.building);
    const std::vector<WifiScan>& scans = r.building->walks[0].scans;
    ASSERT_EQ(scans.size(), 2u);
    EXPECT_EQ(scans[0].timeMs, 1700000010000);
    ASSERT_EQ(scans[0].readings.size(), 1u);
    EXPECT_EQ(scans[0].readings[0], (WifiReading{"01:00:00:00:00:01", -50.0, 2412}));
    ASSERT_EQ(scans[1].readings.size(), 2u);
    EXPECT_EQ(scans[1].readings[0].bssid, "01:00:00:00:00:01");
    EXPECT_EQ(scans[1].readings[1].bssid, "01:00:00:00:00:03");
    const auto stale = withCode(r.diagnostics, "ilc-walk-stale-readings");
    ASSERT_EQ(stale.size(), 1u);
    EXPECT_EQ(stale[0]->severity, Severity::Info);
    EXPECT_EQ(stale[0]->elementId, "walk-walk_stale");
    EXPECT_NE(stale[0]->message.find("2 of 5 Wi-Fi readings"), std::string::npos) << stale[0]->message;

    // A limit of 0 keeps the file's scans as they are.
    IlcWalkOptions keepAll;
    keepAll.maxReadingAgeMs = 0;
    const ImportResult listed = importIlcWalks(fixtureLayout(), {file.string()}, keepAll);
    ASSERT_EQ(listed.building->walks[0].scans.size(), 2u);
    EXPECT_EQ(listed.building->walks[0].scans[0].readings.size(), 2u);
    EXPECT_EQ(listed.building->walks[0].scans[1].readings.size(), 3u);
    EXPECT_TRUE(withCode(listed.diagnostics, "ilc-walk-stale-readings").empty());
}

}  // namespace
}  // namespace libfloor
