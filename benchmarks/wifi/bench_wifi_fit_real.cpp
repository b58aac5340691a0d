// SPDX-License-Identifier: GPL-3.0-or-later
// Fits every fitted model kind to the real mall survey (../shared/data/msilc-site1): floors
// B1..F4 imported, the walks of F1 and F2 as references, half the walks held out, one access
// point per BSSID with its position estimated. Prints the RMSE table (thesis Table 6.14).

#include <libfloor/import/ilc_import.hpp>
#include <libfloor/model/references.hpp>
#include <libfloor/wifi/fit_report.hpp>
#include <libfloor/wifi/observations.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

int main(int argc, char** argv) {
    using namespace libfloor;
    namespace fs = std::filesystem;
    const fs::path site = fs::path(FLOOR_SOURCE_DIR) / ".." / "shared" / "data" / "msilc-site1";
    if (!fs::exists(site)) {
        std::printf("skipped: the real data %s is not there\n", site.string().c_str());
        return 0;
    }
    const int minReadings = argc > 1 ? std::atoi(argv[1]) : 8;
    std::vector<std::string> floors;
    std::vector<std::string> walks;
    for (const char* name : {"B1", "F1", "F2", "F3", "F4"}) {
        if (fs::exists(site / name)) floors.push_back((site / name).string());
        const fs::path paths = site / name / "path_data_files";
        if (!fs::exists(paths)) continue;
        std::vector<std::string> files;
        for (const auto& entry : fs::directory_iterator(paths)) {
            if (entry.path().extension() == ".txt") files.push_back(entry.path().string());
        }
        std::sort(files.begin(), files.end());  // directory order is not deterministic
        walks.insert(walks.end(), files.begin(), files.end());
    }
    ImportResult layout = importIlcLayout(floors);
    if (!layout.building) {
        std::printf("import of the layout failed (%zu diagnostics)\n", layout.diagnostics.size());
        return 1;
    }
    ImportResult imported = importIlcWalks(std::move(*layout.building), walks);
    if (!imported.building) {
        std::printf("import of the walks failed (%zu diagnostics)\n", imported.diagnostics.size());
        return 1;
    }
    Building building = std::move(*imported.building);
    const std::vector<ReferenceSample> samples = collectReferenceSamples(building);
    const int added = addAccessPointsForUnknownBssids(building, samples, minReadings);
    std::size_t walls = 0;
    for (const Floor& f : building.floors) walls += f.walls.size();
    std::printf("site: %zu floors, %zu walls, %zu walks, %zu scans with a position, %d access points (BSSIDs with >= %d readings)\n",
                building.floors.size(), walls, building.walks.size(), samples.size(), added, minReadings);

    WifiFitRequest request;
    request.split = ReferenceSplitMode::ByWalk;
    request.writeBack = false;
    request.fit.candidatesPerFloor = argc > 2 ? std::atoi(argv[2]) : 200;
    request.fit.maxEvaluations = argc > 3 ? std::atoi(argv[3]) : 150;
    request.fit.refinedStarts = 3;
    WifiFitReport total;
    for (WifiModelKind kind : {WifiModelKind::Ld, WifiModelKind::Ldc, WifiModelKind::Ldcw, WifiModelKind::LdcPerFloor,
                               WifiModelKind::LdcPerFloorInside}) {
        request.kinds = {kind};
        const auto start = std::chrono::steady_clock::now();
        WifiFitReport report = fitWifiModels(building, request);
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        std::printf("%-22s fitted in %7.1f s\n", std::string(toString(kind)).c_str(), seconds);
        std::fflush(stdout);
        total.split = report.split;
        total.trainSamples = report.trainSamples;
        total.testSamples = report.testSamples;
        total.models.push_back(std::move(report.models.front()));
    }
    std::printf("split %s: %d training scans, %d test scans\n%s", total.split.c_str(), total.trainSamples,
                total.testSamples, formatRmseTable(total).c_str());
    return 0;
}
