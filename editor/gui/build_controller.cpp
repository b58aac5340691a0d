// SPDX-License-Identifier: GPL-3.0-or-later
#include "gui/build_controller.hpp"

#include "gui/built_map.hpp"

#include <libfloor/bundle/map_build.hpp>

#include <QPromise>
#include <QtConcurrent>

#include <stop_token>

namespace libfloor::editor {
namespace {

void runBuild(QPromise<std::shared_ptr<BuiltMap>>& promise, const Building& building, std::stop_token stop) {
    promise.setProgressRange(0, 100);
    auto map = std::make_shared<BuiltMap>();
    MapBuildOptions options;
    options.includeGrid = true;  // the editor draws the grid beside the mesh
    // QPromise is thread-safe: the Wi-Fi fit reports from its worker threads.
    const MapBuildResult result = buildMapBundle(
        building, options,
        [&](const MapBuildProgress& stage) {
            const int count = std::max(stage.count, 1);
            const int percent = static_cast<int>(100.0 * (stage.index + stage.fraction) / count);
            promise.setProgressValueAndText(percent, QString::fromUtf8(stage.stage.data(), static_cast<qsizetype>(stage.stage.size())));
        },
        stop);
    if (result.cancelled || promise.isCanceled()) return;
    map->diagnostics = result.diagnostics;
    map->bytes = result.bundle;
    if (result.ok) {
        const rt::Status status = map->bundle.open(map->bytes);
        map->ok = status == rt::Status::Ok;
        map->summary = map->ok ? "Built: " + std::to_string(result.counts.meshTriangles) + " mesh triangles, " +
                                     std::to_string(result.counts.gridVertices) + " grid vertices, " +
                                     std::to_string(result.counts.modelledAccessPoints) + " modelled access points" +
                                     (result.counts.empiricAccessPoints > 0
                                          ? " (" + std::to_string(result.counts.empiricAccessPoints) + " empiric)"
                                          : std::string()) +
                                     ", " +
                                     std::to_string(map->bytes.size() / 1024) + " KiB"
                               : "The bundle was built but cannot be read back: " + map->bundle.detail();
    } else {
        map->summary = "The build failed; see the issues panel.";
    }
    promise.addResult(std::move(map));
}

}  // namespace

BuildController::BuildController(QObject* parent) : QObject(parent) {
    connect(&m_watcher, &QFutureWatcherBase::progressValueChanged, this,
            [this](int value) { emit progress(value, m_watcher.progressText()); });
    connect(&m_watcher, &QFutureWatcherBase::finished, this, [this] {
        if (m_watcher.isCanceled() || m_watcher.future().resultCount() == 0) {
            emit canceled();
            return;
        }
        emit finished(m_watcher.result());
    });
}

BuildController::~BuildController() {
    cancel();
    m_watcher.waitForFinished();
}

bool BuildController::isRunning() const { return m_watcher.isRunning(); }

void BuildController::start(Building building) {
    if (isRunning()) return;
    m_stop = std::stop_source();
    m_watcher.setFuture(QtConcurrent::run(runBuild, std::move(building), m_stop.get_token()));
}

// The stop request ends the build at its next step; the future's cancel drops any result.
void BuildController::cancel() {
    m_stop.request_stop();
    m_watcher.cancel();
}

void BuildController::waitForFinished() { m_watcher.waitForFinished(); }

}  // namespace libfloor::editor
