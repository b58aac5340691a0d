// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Runs libfloor's map build (walkable surface, navigation mesh and grid, Wi-Fi predictions,
// bundle) on a worker thread, on a copy of the building, so the editor stays responsive.
// Progress is reported per stage and per step inside a stage (floor, wall, access point, ...).
// Cancel asks the build to stop: the running stage ends at its next step, the worker soon
// after, and no result is delivered (canceled() is emitted instead of finished()).

#include <libfloor/model/building.hpp>

#include <QFutureWatcher>
#include <QObject>

#include <memory>
#include <stop_token>

namespace libfloor::editor {

struct BuiltMap;

class BuildController : public QObject {
    Q_OBJECT
public:
    explicit BuildController(QObject* parent = nullptr);
    ~BuildController() override;

    bool isRunning() const;
    void start(Building building);
    void cancel();

    // Blocks until the running build is done (tests, screenshots).
    void waitForFinished();

signals:
    void progress(int percent, const QString& stage);
    void finished(std::shared_ptr<libfloor::editor::BuiltMap> map);
    void canceled();

private:
    QFutureWatcher<std::shared_ptr<BuiltMap>> m_watcher;
    std::stop_source m_stop;  // of the running build
};

}  // namespace libfloor::editor
