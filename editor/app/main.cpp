// SPDX-License-Identifier: GPL-3.0-or-later
// floor-editor: the desktop floorplan editor. Everything but the command line lives in
// floor_editor_gui, which the tests link too.

#include "gui/build_controller.hpp"
#include "gui/main_window.hpp"
#include "gui/script_runner.hpp"

#include <QApplication>
#include <QCommandLineParser>
#include <QFileInfo>
#include <QTimer>

#include <cstdio>
#include <memory>

int main(int argc, char* argv[]) {
    QApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("floor-editor"));
    QApplication::setOrganizationName(QStringLiteral("libfloor"));

    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral("Desktop editor for *.floorplan.json buildings"));
    parser.addHelpOption();
    parser.addPositionalArgument(QStringLiteral("file"), QStringLiteral("A floorplan to open"), QStringLiteral("[file]"));
    const QCommandLineOption screenshot(QStringLiteral("screenshot"),
                                        QStringLiteral("Save screenshots of every floor's plan and of the 3D view into <dir>, then quit"),
                                        QStringLiteral("dir"));
    const QCommandLineOption build(QStringLiteral("build"), QStringLiteral("With --screenshot: build the map first, so the plan shows the navigation mesh"));
    const QCommandLineOption recovery(QStringLiteral("recovery-dir"), QStringLiteral("Folder for autosaved recovery files"),
                                      QStringLiteral("dir"));
    const QCommandLineOption recover(QStringLiteral("recover"),
                                     QStringLiteral("Restore autosaved work found at the start without asking"));
    const QCommandLineOption script(QStringLiteral("script"),
                                    QStringLiteral("Run an edit script in the editor once it has started (docs/editor.md)"),
                                    QStringLiteral("file"));
    parser.addOptions({screenshot, build, recovery, recover, script});
    parser.process(app);

    libfloor::editor::MainWindow window(parser.value(recovery));
    window.setRecoverWithoutAsking(parser.isSet(recover));
    const QStringList files = parser.positionalArguments();
    const bool screenshots = parser.isSet(screenshot);
    if (!files.isEmpty() && !window.openFile(files.front()) && screenshots) return 1;
    std::unique_ptr<libfloor::editor::ScriptRunner> runner;
    if (parser.isSet(script) && screenshots) {
        std::fprintf(stderr, "floor-editor: --script and --screenshot exclude each other\n");
        return 2;
    }
    if (parser.isSet(script)) {
        QString error;
        runner = libfloor::editor::ScriptRunner::fromFile(window, parser.value(script), &error);
        if (!runner) {
            std::fprintf(stderr, "floor-editor: %s\n", qPrintable(error));
            return 2;
        }
    }
    window.show();
    if (!screenshots) {
        // First what an earlier session left unsaved, then the script (on the recovered work).
        QTimer::singleShot(0, &window, [&window, &runner, opened = !files.isEmpty()] {
            if (opened) window.offerRecoveryOfOpenDocument();
            else window.offerRecovery();
            if (runner) runner->start();
        });
        return QApplication::exec();
    }
    // Screenshot mode: lay the window out, optionally build, save the images and quit.
    QApplication::processEvents();
    if (parser.isSet(build)) {
        window.startBuild();
        window.buildController()->waitForFinished();
        QApplication::processEvents();
    }
    const QString stem = files.isEmpty() ? QStringLiteral("untitled") : QFileInfo(files.front()).fileName().section('.', 0, 0);
    QString error;
    if (!window.saveScreenshots(parser.value(screenshot), stem, &error)) {
        std::fprintf(stderr, "floor-editor: %s\n", qPrintable(error));
        return 1;
    }
    return 0;
}
