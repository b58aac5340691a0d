// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Runs libfloor's map build (walkable surface, navigation mesh and grid, Wi-Fi predictions,
// bundle) on a worker thread, on a copy of the building, so the editor stays responsive.
// Progress is reported per stage. Cancel asks the build to stop before its next stage, so the
// worker ends soon after (a stage already running finishes first) and no result is delivered.

#include <libfloor/model/building.hpp>

#include <QFutureWatcher>
#include <QObject>

#include <memory>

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
};

}  // namespace libfloor::editor
