// SPDX-License-Identifier: GPL-3.0-or-later
// Real data: ILC site 1 (../shared/data/msilc-site1). The building from its floor maps, Wi-Fi
// models (oLDCPFi, thesis final system) fitted on every second survey walk of F1 and F2, a
// bundle built the way `mapcompiler build` does; then the other walks are replayed with an
// unknown start on an unknown floor (5 floors) and scored at their waypoints from each walk's
// first fix on (its first scan; the kNN peer scores from there too). Skips when the
// data is absent. The bounds are what the system reaches (docs/localizer.md has the figures).
#include "localizer_replay_helpers.hpp"

#include <libfloor/bundle/map_build.hpp>
#include <libfloor/import/ilc_import.hpp>
#include <libfloor/model/references.hpp>
#include <libfloor/wifi/fit_report.hpp>
#include <libfloor/wifi/observations.hpp>

#include <libfloor_rt/logs/ilc_sensor_events.hpp>
#include <libfloor_rt/logs/sensor_log_file.hpp>
#include <libfloor_rt/map_bundle.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

namespace libfloor::rt {
namespace {

namespace fs = std::filesystem;

TEST(LocalizerRealData, IlcSite1HeldOutWalksFromAnUnknownStart) {
    const fs::path root = fs::path(FLOOR_SHARED_DIR) / "data" / "msilc-site1";
    if (!fs::exists(root / "F1" / "path_data_files")) GTEST_SKIP() << "real data absent: " << root << " (ILC site 1) not found";

    std::vector<std::string> floors;
    for (const char* f : {"B1", "F1", "F2", "F3", "F4"}) floors.push_back((root / f).string());
    ImportResult layout = importIlcLayout(floors);
    ASSERT_TRUE(layout.building);
    std::vector<std::string> fitWalks, testWalks;
    for (const char* f : {"F1", "F2"}) {
        std::vector<std::string> walks;
        for (const auto& e : fs::directory_iterator(root / f / "path_data_files"))
            if (e.path().extension() == ".txt") walks.push_back(e.path().string());
        std::sort(walks.begin(), walks.end());
        for (std::size_t i = 0; i < walks.size(); ++i) (i % 2 == 0 ? fitWalks : testWalks).push_back(walks[i]);
    }
    ImportResult surveyed = importIlcWalks(*layout.building, fitWalks);
    ASSERT_TRUE(surveyed.building);
    Building building = std::move(*surveyed.building);
    // An access point per radio heard at least 8 times (its virtual APs grouped), as fit-wifi does.
    addAccessPointsForUnknownBssids(building, collectReferenceSamples(building), 8);
    WifiFitRequest request;
    request.kinds = {WifiModelKind::LdcPerFloorInside};
    request.split = ReferenceSplitMode::None;
    request.fit.ridge = 10.0;
    fitWifiModels(building, request);
    MapBuildOptions options;
    options.includeGrid = false;
    options.wifiModel = "ldc-per-floor-inside";
    options.predictionThreshold = -95;
    // The full radio map (every value above -95 dBm, about 20 MB): the localizer's figures.
    // What a 12 MiB prediction budget costs is in docs/localizer.md.
    options.predictionBudgetBytes = 0;
    const MapBuildResult built = buildMapBundle(building, options);
    ASSERT_TRUE(built.ok);
    MapBundle bundle;
    ASSERT_EQ(bundle.open(built.bundle), Status::Ok) << bundle.detail();
    const LocalizerMap map = localizerMapOf(bundle);
    ASSERT_EQ(checkLocalizerMap(map), "");
    std::map<int, int> floorIndex;  // ILC floor number (F1 = 0) -> bundle index
    for (std::size_t i = 0; i < bundle.metadata().floors.size(); ++i)
        if (const auto n = floorFromName(bundle.metadata().floors[i].id)) floorIndex[*n] = static_cast<int>(i);

    std::vector<double> errors;
    std::size_t floorKnown = 0, floorHits = 0;
    for (const std::string& walk : testWalks) {
        const LogReadResult read = readSensorLogFile(walk, LogFormat::Ilc);
        ASSERT_TRUE(read.ok()) << read.error;
        LocalizerConfig config;
        config.threads = 2;
        const test::ReplayRun run = test::replayLog(map, read.log, config);
        std::vector<TruthPoint> truth;
        for (const GroundTruthEvent& g : groundTruthOf(read.log)) {
            TruthPoint t{g.time.tMs, g.x, g.y, std::nullopt};
            if (g.floor && floorIndex.count(*g.floor)) t.floor = floorIndex[*g.floor];
            truth.push_back(t);
        }
        const TrackEvaluation ev = evaluateTrack(run.track, truth);
        for (const PointError& p : ev.points) {
            errors.push_back(p.errorM);
            floorKnown += p.floorKnown;
            floorHits += p.floorHit;
        }
    }
    ASSERT_GT(errors.size(), 100u);
    const double median = quantile(errors, 0.5), p75 = quantile(errors, 0.75), p90 = quantile(errors, 0.9);
    const double floorRate = static_cast<double>(floorHits) / static_cast<double>(std::max<std::size_t>(1, floorKnown));
    std::printf("ILC site 1, %zu held-out walks, %zu waypoints, unknown start and floor: median %.2f m, p75 %.2f m, p90 %.2f m, "
                "floor %.1f %%\n",
                testWalks.size(), errors.size(), median, p75, p90, 100.0 * floorRate);
    // What the system reaches (docs/localizer.md "Real data"), to 0.01 m and 0.1 %. The accuracy
    // issue's real-time targets are median <= 4.0 m, p75 <= 6.0 m, p90 <= 10 m and >= 97 % on the
    // right floor: not reached. The Wi-Fi peer (../shared/tools/knn_peer.py, same split) gives
    // 9.77 / 19.42 / 42.36 m and 91.4 %.
    const auto centimetres = [](double v) { return std::round(v * 100.0) / 100.0; };
    EXPECT_LE(centimetres(median), 6.06);
    EXPECT_LE(centimetres(p75), 12.45);
    EXPECT_LE(centimetres(p90), 25.46);
    EXPECT_GE(std::round(floorRate * 1000.0) / 1000.0, 0.941);
}

}  // namespace
}  // namespace libfloor::rt
