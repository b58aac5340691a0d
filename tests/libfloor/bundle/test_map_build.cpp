// SPDX-License-Identifier: GPL-3.0-or-later
// The office sample through the whole build and back through the runtime's MapBundle.
#include "bundle_test_support.hpp"

#include <libfloor/nav/nav_grid.hpp>
#include <libfloor/nav/nav_mesh.hpp>
#include <libfloor/nav/walkable_surface.hpp>
#include <libfloor/wifi/obstacle_counts.hpp>
#include <libfloor/wifi/propagation_model.hpp>
#include <libfloor/wifi/wifi_environment.hpp>

#include <libfloor_rt/map_bundle.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

namespace libfloor {
namespace {

using testing::AlignedBytes;
using testing::officeBuilding;
using testing::officeBundle;

std::string errorsOf(const MapBuildResult& result) {
    std::string text;
    for (const Diagnostic& d : result.diagnostics)
        if (d.severity == Severity::Error) text += formatDiagnostic(d, "office") + "\n";
    return text;
}

TEST(MapBuild, OfficeBuildsAndOpensInTheRuntime) {
    const MapBuildResult& result = officeBundle();
    ASSERT_TRUE(result.ok) << errorsOf(result);
    AlignedBytes bytes(result.bundle);
    rt::MapBundle bundle;
    ASSERT_EQ(bundle.open(bytes.span()), rt::Status::Ok) << bundle.detail();

    const Building& building = officeBuilding();
    const rt::BundleMetadata& meta = bundle.metadata();
    EXPECT_EQ(meta.buildingId, building.id);
    EXPECT_EQ(meta.buildingName, building.name);
    ASSERT_EQ(meta.floors.size(), building.floors.size());
    for (std::size_t f = 0; f < building.floors.size(); ++f) {
        EXPECT_EQ(meta.floors[f].id, building.floors[f].id);
        EXPECT_EQ(meta.floors[f].elevation, building.floors[f].elevation);
        EXPECT_EQ(bundle.floorIndex(building.floors[f].id), static_cast<int>(f));
    }
    EXPECT_EQ(bundle.floorIndex("no-such-floor"), -1);
    EXPECT_EQ(meta.geoOrigin.has_value(), building.georeference.origin.has_value());
    EXPECT_TRUE(std::is_sorted(meta.buildParameters.begin(), meta.buildParameters.end()));
    EXPECT_NE(std::find(meta.buildParameters.begin(), meta.buildParameters.end(),
                        std::pair<std::string, std::string>{"grid-spacing", "0.25"}),
              meta.buildParameters.end());
    EXPECT_EQ(meta.buildParameters, result.parameters);
    ASSERT_EQ(result.chunks.size(), bundle.container().chunks().size());
}

TEST(MapBuild, MeshAndGridAreTheLibraryOnesRecordForRecord) {
    const MapBuildResult& result = officeBundle();
    ASSERT_TRUE(result.ok) << errorsOf(result);
    AlignedBytes bytes(result.bundle);
    rt::MapBundle bundle;
    ASSERT_EQ(bundle.open(bytes.span()), rt::Status::Ok) << bundle.detail();

    const Building& building = officeBuilding();
    const WalkableSurface surface = computeWalkableSurface(building);
    const NavMesh mesh = buildNavMesh(building, surface);
    const rt::NavMeshView& view = bundle.navMesh();
    ASSERT_EQ(view.vertices.size(), mesh.vertices.size());
    ASSERT_EQ(view.triangles.size(), mesh.triangles.size());
    ASSERT_EQ(view.elevatorStops.size(), mesh.elevatorStops.size());
    ASSERT_EQ(view.cabinTriangles.size(), mesh.cabinTriangles.size());
    EXPECT_EQ(std::memcmp(view.vertices.data(), mesh.vertices.data(), mesh.vertices.size() * sizeof(rt::NavVertex)), 0);
    EXPECT_EQ(std::memcmp(view.triangles.data(), mesh.triangles.data(), mesh.triangles.size() * sizeof(rt::NavTriangle)), 0);
    EXPECT_EQ(view.floorCount, building.floors.size());
    ASSERT_EQ(bundle.navElements().size(), mesh.elementIds.size());
    for (std::size_t e = 0; e < mesh.elementIds.size(); ++e) EXPECT_EQ(bundle.navElements()[e].id, mesh.elementIds[e]);
    // Doors keep their kind and width for routing.
    bool sawDoor = false;
    for (const rt::NavElement& element : bundle.navElements())
        if (element.kind == rt::NavElementKind::Door) {
            sawDoor = true;
            EXPECT_GT(element.doorWidth, 0.5f) << element.id;
        }
    EXPECT_TRUE(sawDoor);

    ASSERT_TRUE(bundle.hasNavGrid());
    const NavGrid grid = buildNavGrid(building, surface);
    EXPECT_EQ(bundle.navGrid().vertices.size(), grid.vertices.size());
    EXPECT_EQ(bundle.navGrid().neighbours.size(), grid.neighbours.size());
    EXPECT_EQ(result.counts.gridVertices, grid.vertices.size());
}

TEST(MapBuild, TablesCarryTheBuildingsElements) {
    const MapBuildResult& result = officeBundle();
    ASSERT_TRUE(result.ok) << errorsOf(result);
    AlignedBytes bytes(result.bundle);
    rt::MapBundle bundle;
    ASSERT_EQ(bundle.open(bytes.span()), rt::Status::Ok) << bundle.detail();
    const Building& building = officeBuilding();

    ASSERT_EQ(bundle.accessPoints().size(), building.accessPoints.size());
    for (std::size_t i = 0; i < building.accessPoints.size(); ++i) {
        EXPECT_EQ(bundle.accessPoints()[i].id, building.accessPoints[i].id);
        EXPECT_EQ(bundle.accessPoints()[i].bssids, building.accessPoints[i].bssids);
    }
    ASSERT_EQ(bundle.beacons().size(), building.beacons.size());
    for (std::size_t i = 0; i < building.beacons.size(); ++i) {
        EXPECT_EQ(bundle.beacons()[i].id, building.beacons[i].id);
        EXPECT_EQ(bundle.beacons()[i].uuid, building.beacons[i].uuid);
        EXPECT_EQ(bundle.beacons()[i].major, building.beacons[i].major.value_or(-1));
    }
    std::size_t rooms = 0, pois = 0, walls = 0;
    for (const Floor& floor : building.floors) {
        rooms += floor.rooms.size();
        pois += floor.pois.size();
        walls += floor.walls.size();
    }
    EXPECT_EQ(bundle.places().size(), rooms + pois);
    EXPECT_EQ(bundle.display().walls.size(), walls);
    for (const rt::BundlePlace& place : bundle.places()) {
        if (!place.isRoom) continue;
        EXPECT_GE(place.outline.size(), 3u) << place.id;
    }
    EXPECT_TRUE(bundle.model3d().empty());
}

// The localizer reads the model at mesh vertex v from WPMV: within the rounding's half dB of
// the model itself, for every stored value (the office fits the budget at 1 dB levels, which
// keep whole dBm exactly; nothing is capped); weaker ones read as the threshold.
// Without the survey correction the stored values are the model's (with it, see below).
TEST(MapBuild, MeshPredictionsReproduceTheModelWithinHalfADecibel) {
    const MapBuildResult result = buildMapBundle(officeBuilding(), MapBuildOptions{.surveyCorrection = false});
    ASSERT_TRUE(result.ok) << errorsOf(result);
    EXPECT_FALSE(result.counts.surveyCorrected);
    AlignedBytes bytes(result.bundle);
    rt::MapBundle bundle;
    ASSERT_EQ(bundle.open(bytes.span()), rt::Status::Ok) << bundle.detail();
    const Building& building = officeBuilding();
    const WifiEnvironment environment(building);
    const rt::WifiPredictionView& predictions = bundle.meshPredictions();
    ASSERT_EQ(predictions.pointCount, bundle.navMesh().vertices.size());
    ASSERT_EQ(predictions.accessPointCount, bundle.accessPoints().size());
    EXPECT_GT(result.counts.modelledAccessPoints, 0u);

    const WifiModelTraits traits = traitsOf(WifiModelKind::Ldcw);
    double worst = 0.0;
    std::size_t compared = 0;
    for (std::uint32_t ap = 0; ap < bundle.accessPoints().size(); ++ap) {
        const rt::BundleAccessPoint& entry = bundle.accessPoints()[ap];
        if (entry.model.empty()) continue;
        EXPECT_EQ(entry.model, "ldcw");
        PropagationParams params;
        params.position = {entry.x, entry.y, entry.z};
        params.txPower = entry.txPower;
        params.exponent = entry.exponent;
        params.slabAttenuation = entry.floorAttenuation;
        for (std::size_t m = 0; m < kWallMaterialCount; ++m) params.wallAttenuation[m] = entry.wallAttenuation[m];
        params.wallAttenuation[kDoorObstacle] = entry.doorAttenuation;
        for (std::uint32_t v = 0; v < predictions.pointCount; v += 7) {
            const rt::NavVertex& vertex = bundle.navMesh().vertices[v];
            const double model = predictRssi(environment, params, traits, {vertex.x, vertex.y, vertex.z + predictions.height});
            const double stored = predictions.at(v, ap);
            if (model >= predictions.threshold - 0.5) {
                worst = std::max(worst, std::abs(stored - model));
                ++compared;
            } else {
                EXPECT_EQ(stored, predictions.threshold);
            }
        }
    }
    EXPECT_GT(compared, 100u);
    EXPECT_EQ(result.counts.meshMaxPerPoint, 0u);
    EXPECT_EQ(predictions.stepDb, 1);
    EXPECT_LE(worst, 0.5 + 1e-4);
    EXPECT_EQ(predictions.at(predictions.pointCount, 0), predictions.threshold);  // out of range reads as the threshold
    EXPECT_TRUE(predictions.sigma.empty());  // no WSMV without the correction
    EXPECT_EQ(predictions.sigmaAt(0), 0.0);
    EXPECT_EQ(bundle.container().find(rt::kChunkWifiSigmaMesh), nullptr);
    const auto& params = bundle.metadata().buildParameters;
    EXPECT_NE(std::find(params.begin(), params.end(), std::pair<std::string, std::string>{"survey-correction", "no"}),
              params.end());
}

// The office's 40 references (3 scans each) correct the fitted ldcw map: at the references the
// corrected map lies closer to their mean readings than the model, and the σ per vertex is
// stored for the mesh and the grid. The references are the survey model plus independent 3 dB
// noise (samples/README.md), so the cross-validation finds almost nothing spatial to correct:
// σ hardly varies (it is the noise everywhere).
TEST(MapBuild, TheSurveyCorrectionFollowsTheReferencesAndStoresSigma) {
    const MapBuildResult& result = officeBundle();
    ASSERT_TRUE(result.ok) << errorsOf(result);
    ASSERT_TRUE(result.counts.surveyCorrected);
    EXPECT_EQ(result.counts.surveyPlaces, officeBuilding().references.size());
    const MapBuildResult plain = buildMapBundle(officeBuilding(), MapBuildOptions{.surveyCorrection = false});
    ASSERT_TRUE(plain.ok) << errorsOf(plain);
    AlignedBytes bytes(result.bundle);
    AlignedBytes plainBytes(plain.bundle);
    rt::MapBundle bundle;
    rt::MapBundle model;
    ASSERT_EQ(bundle.open(bytes.span()), rt::Status::Ok) << bundle.detail();
    ASSERT_EQ(model.open(plainBytes.span()), rt::Status::Ok) << model.detail();
    const auto& params = bundle.metadata().buildParameters;
    EXPECT_NE(std::find(params.begin(), params.end(), std::pair<std::string, std::string>{"survey-correction", "yes"}),
              params.end());
    const Diagnostic* note = nullptr;
    for (const Diagnostic& d : result.diagnostics)
        if (d.code == "wifi-survey-correction") note = &d;
    ASSERT_NE(note, nullptr);
    EXPECT_EQ(note->severity, Severity::Info);
    std::printf("%s\n", note->message.c_str());

    for (const rt::WifiPredictionView* view : {&bundle.meshPredictions(), &bundle.gridPredictions()}) {
        ASSERT_EQ(view->sigma.size(), view->pointCount);
        EXPECT_FLOAT_EQ(view->sigmaStep, 0.25f);
    }
    // Mean reading per (reference, AP) against the map at the nearest mesh vertex.
    const rt::NavMeshView& mesh = bundle.navMesh();
    const Building& building = officeBuilding();
    std::map<std::string, std::uint32_t> apOfBssid;
    for (std::uint32_t a = 0; a < bundle.accessPoints().size(); ++a)
        for (const std::string& b : bundle.accessPoints()[a].bssids) apOfBssid[b] = a;
    double correctedSquared = 0.0, modelSquared = 0.0, sigmaNear = 0.0;
    int count = 0, places = 0;
    for (const ReferenceMeasurement& ref : building.references) {
        const double z = building.floors[bundle.floorIndex(ref.floor)].elevation;
        std::uint32_t nearest = 0;
        double best = 1e9;
        for (std::uint32_t v = 0; v < mesh.vertices.size(); ++v) {
            const double d = std::hypot(mesh.vertices[v].x - ref.position.x, mesh.vertices[v].y - ref.position.y) +
                             std::abs(mesh.vertices[v].z - z);
            if (d < best) best = d, nearest = v;
        }
        std::map<std::uint32_t, std::pair<double, int>> readings;
        for (const WifiScan& scan : ref.scans)
            for (const WifiReading& r : scan.readings) {
                auto& [sum, n] = readings[apOfBssid.at(r.bssid)];
                sum += r.rssi;
                ++n;
            }
        for (const auto& [ap, sumCount] : readings) {
            const double mean = sumCount.first / sumCount.second;
            correctedSquared += std::pow(mean - bundle.meshPredictions().at(nearest, ap), 2);
            modelSquared += std::pow(mean - model.meshPredictions().at(nearest, ap), 2);
            ++count;
        }
        sigmaNear += bundle.meshPredictions().sigmaAt(nearest);
        ++places;
    }
    const double correctedRmse = std::sqrt(correctedSquared / count);
    const double modelRmse = std::sqrt(modelSquared / count);
    double sigmaMax = 0.0, sigmaMin = 1e9;
    for (std::uint32_t v = 0; v < mesh.vertices.size(); ++v) {
        sigmaMax = std::max(sigmaMax, bundle.meshPredictions().sigmaAt(v));
        sigmaMin = std::min(sigmaMin, bundle.meshPredictions().sigmaAt(v));
    }
    std::printf("at the references: map %.2f dB RMS from their mean readings, model %.2f dB; sigma %.2f dB there on "
                "average, %.2f to %.2f dB over the mesh\n",
                correctedRmse, modelRmse, sigmaNear / places, sigmaMin, sigmaMax);
    EXPECT_LT(correctedRmse, modelRmse);
    EXPECT_LE(sigmaNear / places, sigmaMax);
    EXPECT_GE(sigmaMin, 0.25);
    // The grid's σ has the same range as the mesh's: both come from one correction.
    double gridMax = 0.0;
    for (std::uint32_t v = 0; v < bundle.gridPredictions().pointCount; ++v) gridMax = std::max(gridMax, bundle.gridPredictions().sigmaAt(v));
    EXPECT_NEAR(gridMax, sigmaMax, 0.5);
}

TEST(MapBuild, TwoBuildsAreByteIdentical) {
    const MapBuildResult again = buildMapBundle(officeBuilding(), MapBuildOptions{.includeGrid = true});
    ASSERT_TRUE(again.ok) << errorsOf(again);
    EXPECT_TRUE(again.bundle == officeBundle().bundle);
}

TEST(MapBuild, OptionsChangeTheBundleAndAreStored) {
    MapBuildOptions options;
    options.includeGrid = false;
    options.maxEdgeLength = 3.0;
    const MapBuildResult result = buildMapBundle(officeBuilding(), options);
    ASSERT_TRUE(result.ok) << errorsOf(result);
    AlignedBytes bytes(result.bundle);
    rt::MapBundle bundle;
    ASSERT_EQ(bundle.open(bytes.span()), rt::Status::Ok) << bundle.detail();
    EXPECT_FALSE(bundle.hasNavGrid());
    EXPECT_EQ(bundle.gridPredictions().pointCount, 0u);
    const auto& params = bundle.metadata().buildParameters;
    EXPECT_NE(std::find(params.begin(), params.end(), std::pair<std::string, std::string>{"max-edge", "3"}), params.end());
    EXPECT_NE(std::find(params.begin(), params.end(), std::pair<std::string, std::string>{"grid", "no"}), params.end());
}

// The source names the WGS-84 position of some frame point; the bundle that of the frame's
// origin, and the rotation from the frame's x axis to east.
TEST(MapBuild, GeoOriginIsMovedToTheFrameOrigin) {
    Building building = officeBuilding();
    ASSERT_TRUE(building.georeference.origin.has_value());
    GeoOrigin& origin = *building.georeference.origin;
    origin.rotationDeg = 0.0;
    origin.local = {100.0, 0.0, 2.0};  // the georeferenced point lies 100 m east of the frame origin
    const MapBuildResult result = buildMapBundle(building, MapBuildOptions{.includeGrid = false});
    ASSERT_TRUE(result.ok) << errorsOf(result);
    AlignedBytes bytes(result.bundle);
    rt::MapBundle bundle;
    ASSERT_EQ(bundle.open(bytes.span()), rt::Status::Ok) << bundle.detail();
    ASSERT_TRUE(bundle.metadata().geoOrigin.has_value());
    const rt::BundleGeoOrigin& geo = *bundle.metadata().geoOrigin;
    constexpr double kMetresPerDegree = 111'320.0;  // along a parallel at the equator, times cos(latitude)
    const double westMetres = (origin.longitude - geo.longitude) * kMetresPerDegree * std::cos(origin.latitude * 3.14159265358979 / 180);
    EXPECT_NEAR(westMetres, 100.0, 0.5);
    EXPECT_NEAR(geo.latitude, origin.latitude, 1e-9);
    EXPECT_DOUBLE_EQ(geo.altitude, origin.altitude - 2.0);
    EXPECT_DOUBLE_EQ(geo.localX, 100.0);

    origin.rotationDeg = 23.0;
    origin.local = {};
    const MapBuildResult rotated = buildMapBundle(building, MapBuildOptions{.includeGrid = false});
    AlignedBytes rotatedBytes(rotated.bundle);
    ASSERT_EQ(bundle.open(rotatedBytes.span()), rt::Status::Ok) << bundle.detail();
    EXPECT_DOUBLE_EQ(bundle.metadata().geoOrigin->rotationDeg, -23.0);
    EXPECT_DOUBLE_EQ(bundle.metadata().geoOrigin->longitude, origin.longitude);
}

TEST(MapBuild, GivenParametersAreUsedAndMissingOnesAreWarnings) {
    // Without fitting (and without the empiric fallback, test_map_build_empiric.cpp), the
    // office's access points have no ldcw parameters: warnings, no predictions.
    MapBuildOptions noFit;
    noFit.fitWhenMissing = false;
    noFit.empiricFallback = false;
    noFit.includeGrid = false;
    const MapBuildResult bare = buildMapBundle(officeBuilding(), noFit);
    ASSERT_TRUE(bare.ok) << errorsOf(bare);
    EXPECT_EQ(bare.counts.modelledAccessPoints, 0u);
    EXPECT_EQ(bare.counts.meshPredictions, 0u);
    EXPECT_FALSE(bare.counts.fitted);
    std::size_t warnings = 0;
    for (const Diagnostic& d : bare.diagnostics)
        if (d.code == "wifi-model-missing" && d.severity == Severity::Warning && !d.elementId.empty()) ++warnings;
    EXPECT_EQ(warnings, officeBuilding().accessPoints.size());

    // Parameters in the file are taken as they are (wifi-fit = given) and predicted with.
    Building withParams = officeBuilding();
    for (AccessPoint& ap : withParams.accessPoints) {
        WifiModelParams params;
        params.model = "ld";
        params.txPower = -35.0;
        params.exponent = 2.2;
        ap.models.push_back(params);
    }
    MapBuildOptions ld;
    ld.wifiModel = "ld";
    ld.includeGrid = false;
    const MapBuildResult given = buildMapBundle(withParams, ld);
    ASSERT_TRUE(given.ok) << errorsOf(given);
    EXPECT_FALSE(given.counts.fitted);
    EXPECT_EQ(given.counts.modelledAccessPoints, withParams.accessPoints.size());
    AlignedBytes bytes(given.bundle);
    rt::MapBundle bundle;
    ASSERT_EQ(bundle.open(bytes.span()), rt::Status::Ok) << bundle.detail();
    EXPECT_EQ(bundle.accessPoints().front().txPower, -35.0);
    EXPECT_EQ(bundle.accessPoints().front().model, "ld");
    const auto& params = bundle.metadata().buildParameters;
    EXPECT_NE(std::find(params.begin(), params.end(), std::pair<std::string, std::string>{"wifi-fit", "given"}), params.end());
}

TEST(MapBuild, BadOptionsAndInvalidBuildingsNameTheProblem) {
    MapBuildOptions options;
    options.wifiModel = "no-such-model";
    options.gridSpacing = 0.123;
    const MapBuildResult result = buildMapBundle(officeBuilding(), options);
    EXPECT_FALSE(result.ok);
    EXPECT_TRUE(result.bundle.empty());
    ASSERT_EQ(result.diagnostics.size(), 2u);
    EXPECT_NE(result.diagnostics[0].message.find("grid-spacing"), std::string::npos);
    EXPECT_NE(result.diagnostics[1].message.find("no-such-model"), std::string::npos);

    Building broken = officeBuilding();
    broken.floors.front().walls.front().end = broken.floors.front().walls.front().start;  // zero length
    const MapBuildResult invalid = buildMapBundle(broken);
    EXPECT_FALSE(invalid.ok);
    EXPECT_TRUE(invalid.bundle.empty());
    bool named = false;
    for (const Diagnostic& d : invalid.diagnostics)
        if (d.severity == Severity::Error && d.elementId == broken.floors.front().walls.front().id && !d.pointer.empty()) named = true;
    EXPECT_TRUE(named);
}

}  // namespace
}  // namespace libfloor
