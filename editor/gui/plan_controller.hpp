// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Deployment planning in the editor (docs/planning.md), on a worker thread as the map build is
// (build_controller.hpp):
//   accuracy  the expected-accuracy map of a built map's bundle (prepareAccuracyModel, then
//             evaluateAccuracy): the overlay the View menu shows, green 0 m through yellow to
//             red at 10 m and beyond, as `mapcompiler plan --accuracy-svg` draws it;
//   plan      Build ▸ Plan…: the building compiled as `mapcompiler plan` compiles it (default
//             options), the map, and proposeDevices for the beacons and access points asked for.
// One job at a time. cancel() asks the running one to stop: the map build, the accuracy model
// (between transmitters), the map's evaluation (per floor) and the placement search (before every
// greedy step and every candidate) check the request, the worker returns soon after, and
// cancelled() is emitted instead of the job's result. Destroying the controller cancels and waits.

#include <libfloor/diagnostics.hpp>
#include <libfloor/model/building.hpp>
#include <libfloor/plan/accuracy_map.hpp>
#include <libfloor/plan/device_placement.hpp>

#include <QColor>
#include <QFutureWatcher>
#include <QObject>
#include <QPolygonF>

#include <cstdint>
#include <memory>
#include <stop_token>
#include <string>
#include <utility>
#include <vector>

namespace libfloor::editor {

struct BuiltMap;

// The legend's top: bounds at or above it share the last colour (AccuracySvgOptions::scaleMaxM).
inline constexpr double kAccuracyScaleMaxM = 10.0;
// The colour of an expected-accuracy bound in metres: the SVG's four stops (green, light green,
// orange, red) blended linearly over 0 .. kAccuracyScaleMaxM.
QColor accuracyColour(double boundM);

// The expected-accuracy map of one bundle, with the mesh triangles in scene coordinates.
struct AccuracyOverlay {
    std::vector<std::string> floorIds;   // the bundle's floor order
    std::vector<QPolygonF> triangles;    // per mesh triangle
    std::vector<std::uint16_t> triangleFloor;
    AccuracyMap map;

    // The floor's triangles coloured by their bound; empty for a floor the map does not have.
    std::vector<std::pair<QPolygonF, QColor>> cells(const std::string& floorId) const;
    // The floor's figures, null for a floor the map does not have.
    const FloorAccuracy* figures(const std::string& floorId) const;
};

// The map of `model` as an overlay (the model's mesh is the bundle's).
AccuracyOverlay makeAccuracyOverlay(const AccuracyModel& model, AccuracyMap map);

// An overlay colour dimmed (half-way to light grey): the overlay of a build the document has
// changed since.
QColor staleOverlayColour(const QColor& colour);

struct PlanResult {
    bool ok = false;
    std::string message;                 // the status line: what was proposed, or why nothing was
    std::vector<Diagnostic> diagnostics; // the build's and the search's
    PlacementOptions options;
    std::vector<ProposedDevice> devices;
    AccuracyOverlay before;              // without the proposed devices
    AccuracyOverlay after;               // with all of them
};

class PlanController : public QObject {
    Q_OBJECT
public:
    explicit PlanController(QObject* parent = nullptr);
    ~PlanController() override;

    bool isRunning() const;
    // Whether the running job is Build ▸ Plan… (else the accuracy map); false when none runs.
    bool isPlanRunning() const;
    // Both refuse (return false) while a job is running.
    bool startAccuracy(std::shared_ptr<const BuiltMap> map, AccuracyMapOptions options = {});
    bool startPlan(Building building, PlacementOptions options, AccuracyMapOptions accuracy = {});
    // Asks the running job to stop (nothing when none runs); it then ends with cancelled().
    void cancel();
    // Blocks until the running job is done (tests).
    void waitForFinished();

signals:
    // `source` is the built map the overlay was computed from.
    void accuracyFinished(std::shared_ptr<const libfloor::editor::AccuracyOverlay> overlay,
                          std::shared_ptr<const libfloor::editor::BuiltMap> source);
    void planFinished(std::shared_ptr<const libfloor::editor::PlanResult> result, libfloor::Building building);
    // A job stopped by cancel(): `plan` for Build ▸ Plan…, else the accuracy map. No result.
    void cancelled(bool plan);
    // A job started or ended (finished or cancelled): for the window's Cancel controls.
    void runningChanged(bool running);

private:
    struct Outcome;
    QFutureWatcher<std::shared_ptr<Outcome>> m_watcher;
    std::stop_source m_stop;
    bool m_planJob = false;
};

}  // namespace libfloor::editor
