// SPDX-License-Identifier: GPL-3.0-or-later
// File > Import under QT_QPA_PLATFORM=offscreen: every importer on the repository's fixtures,
// through MainWindow::importBuilding (the dialog's import without the modal dialog) and once
// through the menu and its dialog; the importer's notes land in the Issues panel, and clicking
// one selects the element built from its source feature.

#include "core/building_import.hpp"
#include "core/document.hpp"
#include "core/element_store.hpp"
#include "gui/floor_scene.hpp"
#include "gui/floor_view.hpp"
#include "gui/import_dialog.hpp"
#include "gui/issues_panel.hpp"
#include "gui/main_window.hpp"

#include <libfloor/import/geojson_import.hpp>
#include <libfloor/import/ilc_import.hpp>
#include <libfloor/import/indoorgml_import.hpp>
#include <libfloor/import/osm_import.hpp>

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFile>
#include <QLineEdit>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QSpinBox>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

using namespace libfloor;
using namespace libfloor::editor;

namespace {

const QString kData = QStringLiteral(FLOOR_SOURCE_DIR "/tests/data");

// The repository's OSM office with the main entrance (node 1000) given a 3 m width: wider than
// the wall it sits on, so the importer narrows it and says so.
QString wideDoorOsm(const QTemporaryDir& dir) {
    QFile source(kData + QStringLiteral("/osm/two-level-office.osm"));
    if (!source.open(QIODevice::ReadOnly)) return {};
    QByteArray text = source.readAll();
    const QByteArray node = "<node id=\"1000\" version=\"1\" lat=\"47.3780540\" lon=\"8.5400000\">\n";
    const qsizetype at = text.indexOf(node);
    if (at < 0) return {};
    text.insert(at + node.size(), "    <tag k=\"width\" v=\"3\"/>\n");
    const QString path = dir.filePath(QStringLiteral("wide-door.osm"));
    QFile out(path);
    if (!out.open(QIODevice::WriteOnly) || out.write(text) != text.size()) return {};
    return path;
}

// Clicks OK on the next message box once it is shown, keeping its text.
void closeNextMessageBox(QString& text) {
    QTimer::singleShot(0, [&text] {
        auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
        QVERIFY(box);
        text = box->text();
        box->button(QMessageBox::Ok)->click();
    });
}

// FLOOR_EDITOR_IMPORT_GRABS=<folder>: the menu test saves what it shows there (dialog, window
// with the Issues panel) as PNG files for a look; the checks are the same without it.
void saveGrab(QWidget* widget, const char* name) {
    const QString folder = qEnvironmentVariable("FLOOR_EDITOR_IMPORT_GRABS");
    if (folder.isEmpty()) return;
    QDir().mkpath(folder);
    widget->grab().save(QDir(folder).filePath(QString::fromLatin1(name)));
}

}  // namespace

class EditorImportTest : public QObject {
    Q_OBJECT

private:
    std::unique_ptr<MainWindow> m_window;

    const Building& building() { return m_window->document()->building(); }
    IssuesPanel* issues() { return m_window->issuesPanel(); }

    QTreeWidgetItem* issueRow(const QString& code, int nth = 0) {
        for (int i = 0; i < issues()->topLevelItemCount(); ++i) {
            QTreeWidgetItem* item = issues()->topLevelItem(i);
            if (item->text(IssuesPanel::kCode) == code && nth-- == 0) return item;
        }
        return nullptr;
    }

    // The row of `code` lists `element` and names its source; a click on it shows `floor` with
    // just that element selected.
    void checkLinkedIssue(const QString& code, const std::string& element, const std::string& floor, const QString& source) {
        QTreeWidgetItem* row = issueRow(code);
        QVERIFY2(row, qPrintable(code));
        QCOMPARE(row->text(IssuesPanel::kElement).toStdString(), element);
        QCOMPARE(row->data(IssuesPanel::kElement, IssuesPanel::kElementRole).toString().toStdString(), element);
        QVERIFY2(row->text(IssuesPanel::kSource).contains(source), qPrintable(row->text(IssuesPanel::kSource)));
        QVERIFY(findElement(building(), element));
        m_window->setCurrentFloor(building().floors.back().id == floor ? building().floors.front().id : building().floors.back().id);
        issues()->scrollToItem(row);
        QTest::mouseClick(issues()->viewport(), Qt::LeftButton, {}, issues()->visualItemRect(row).center());
        QCOMPARE(m_window->currentFloor(), floor);
        QCOMPARE(m_window->currentScene()->selectedIds(), std::vector<std::string>{element});
    }

    // Every importer note is listed, in the importer's order, before the live validation.
    void checkAllListed(const std::vector<Diagnostic>& diagnostics) {
        QCOMPARE(issues()->importIssues().size(), diagnostics.size());
        QVERIFY(issues()->topLevelItemCount() >= int(diagnostics.size()));
        for (std::size_t i = 0; i < diagnostics.size(); ++i) {
            QCOMPARE(issues()->importIssues()[i].diagnostic, diagnostics[i]);
            QCOMPARE(issues()->topLevelItem(int(i))->text(IssuesPanel::kCode).toStdString(), diagnostics[i].code);
            QVERIFY(issues()->topLevelItem(int(i))->text(IssuesPanel::kSource).startsWith(QStringLiteral("import: ")));
        }
    }

private slots:
    void init() {
        m_window = std::make_unique<MainWindow>(QString::fromLatin1(FLOOR_BINARY_DIR) + "/tests/editor/scratch/import-recovery");
        m_window->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_window.get()));
    }

    void cleanup() {
        m_window->document()->undoStack()->clear();
        m_window.reset();
    }

    void fileMenuHasOneImportPerImporter() {
        QStringList names;
        for (const ImporterInfo& importer : importers()) {
            QAction* action = m_window->findChild<QAction*>(QString::fromLatin1(importer.objectName));
            QVERIFY2(action, importer.objectName);
            names << action->text();
        }
        QCOMPARE(names, (QStringList{QStringLiteral("Import ILC layout…"), QStringLiteral("Import GeoJSON / IMDF file…"),
                                     QStringLiteral("Import IMDF folder…"), QStringLiteral("Import OpenStreetMap indoor…"),
                                     QStringLiteral("Import IndoorGML…"), QStringLiteral("Import DXF plan…"),
                                     QStringLiteral("Import ILC walks…")}));
    }

    void ilcLayoutWithOptions() {
        ImportRequest request;
        request.format = ImportFormat::IlcLayout;
        request.path = kData + QStringLiteral("/ilc/mall-floor-property");
        request.ilc.floorHeight = 6.0;
        request.ilc.unitsWalkable = true;
        QVERIFY(m_window->importBuilding(request));
        IlcLayoutOptions options = request.ilc;
        options.outputDirectory = request.path.toStdString();
        const ImportResult direct = importIlcLayout({request.path.toStdString() + "/F1", request.path.toStdString() + "/F2"}, options);
        QVERIFY(direct.building);
        QVERIFY(building() == *direct.building);
        QCOMPARE(building().floors.size(), std::size_t{2});
        QCOMPARE(building().floors[1].elevation, 6.0);
        QVERIFY(building().floors[0].rooms.front().walkable);
        QVERIFY(m_window->document()->isDirty());
        checkAllListed(direct.diagnostics);
        // The sliver (feature 7, its only ring degenerate) became nothing: the row names it only.
        QTreeWidgetItem* sliver = issueRow(QStringLiteral("import-degenerate-ring"));
        QVERIFY(sliver);
        QCOMPARE(sliver->text(IssuesPanel::kElement), QString());
        QCOMPARE(sliver->text(IssuesPanel::kSource),
                 QStringLiteral("import: mall-floor-property · F1-unit-7 · /features/7/geometry/coordinates/0"));
        QVERIFY(!findElement(building(), "F1-unit-7"));
        // A floor's note shows that floor.
        QTreeWidgetItem* image = issueRow(QStringLiteral("ilc-missing-image"), 1);
        QVERIFY(image);
        QCOMPARE(image->text(IssuesPanel::kElement), QStringLiteral("F2"));
        m_window->setCurrentFloor("F1");
        QTest::mouseClick(issues()->viewport(), Qt::LeftButton, {}, issues()->visualItemRect(image).center());
        QCOMPARE(m_window->currentFloor(), std::string("F2"));
    }

    void geoJsonFileWithMapping() {
        ImportRequest request;
        request.format = ImportFormat::GeoJson;
        request.path = kData + QStringLiteral("/geojson/utm32n-office.geojson");
        request.geoJson.mappingFile = (kData + QStringLiteral("/geojson/utm32n-mapping.json")).toStdString();
        QVERIFY(m_window->importBuilding(request));
        const ImportResult direct = importGeoJson(request.path.toStdString(), request.geoJson);
        QVERIFY(direct.building);
        QVERIFY(building() == *direct.building);
        QCOMPARE(building().floors.size(), std::size_t{2});
        QCOMPARE(building().stairs.size(), std::size_t{1});
        checkAllListed(direct.diagnostics);
        checkLinkedIssue(QStringLiteral("geojson-opening-wall"), "F0-door-1", "F0", QStringLiteral("utm32n-office.geojson · /features/8"));
        // A feature left out has nothing to show: its row names the source only.
        QTreeWidgetItem* unmapped = issueRow(QStringLiteral("geojson-unmapped-value"));
        QVERIFY(unmapped);
        QCOMPARE(unmapped->text(IssuesPanel::kElement), QString());
        QVERIFY(unmapped->text(IssuesPanel::kSource).contains(QStringLiteral("/features/12/properties/type")));
        m_window->setCurrentFloor("F1");
        QTest::mouseClick(issues()->viewport(), Qt::LeftButton, {}, issues()->visualItemRect(unmapped).center());
        QCOMPARE(m_window->currentFloor(), std::string("F1"));
    }

    void imdfFolder() {
        ImportRequest request;
        request.format = ImportFormat::ImdfFolder;
        request.path = kData + QStringLiteral("/geojson/imdf-venue/");
        request.geoJson.floorHeight = 5.0;
        QVERIFY(m_window->importBuilding(request));
        const ImportResult direct = importGeoJson(request.path.toStdString(), request.geoJson);
        QVERIFY(direct.building);
        QVERIFY(building() == *direct.building);
        QCOMPARE(building().floors.size(), std::size_t{2});
        QCOMPARE(building().floors[1].elevation, 5.0);
        checkAllListed(direct.diagnostics);
        // The footprint is not imported: the row names the IMDF feature (file in the message, id, pointer).
        QTreeWidgetItem* footprint = issueRow(QStringLiteral("imdf-not-imported"));
        QVERIFY(footprint);
        QCOMPARE(footprint->text(IssuesPanel::kElement), QString());
        QCOMPARE(footprint->text(IssuesPanel::kSource),
                 QStringLiteral("import: imdf-venue · 00000000-0000-4000-8000-000000000101 · /features/0"));
        QVERIFY(footprint->text(IssuesPanel::kMessage).contains(QStringLiteral("footprint.geojson")));
    }

    void osmWithBuildingOption() {
        QTemporaryDir dir;
        const QString path = wideDoorOsm(dir);
        QVERIFY(!path.isEmpty());
        ImportRequest request;
        request.format = ImportFormat::Osm;
        request.path = path;
        request.osm.building = "way/100";
        request.osm.floorHeight = 3.5;
        QVERIFY(m_window->importBuilding(request));
        const ImportResult direct = importOsm(path.toStdString(), request.osm);
        QVERIFY(direct.building);
        QVERIFY(building() == *direct.building);
        QCOMPARE(building().floors.size(), std::size_t{2});
        QCOMPARE(building().floors[1].elevation, 3.5);
        checkAllListed(direct.diagnostics);
        checkLinkedIssue(QStringLiteral("osm-door-narrowed"), "L0-door-n1000", "L0", QStringLiteral("wide-door.osm · node/1000 · /node/1000"));
    }

    void indoorGml() {
        ImportRequest request;
        request.format = ImportFormat::IndoorGml;
        request.path = kData + QStringLiteral("/indoorgml/two-storey.gml");
        request.indoorGml.doorWidth = 1.2;
        QVERIFY(m_window->importBuilding(request));
        const ImportResult direct = importIndoorGml(request.path.toStdString(), request.indoorGml);
        QVERIFY(direct.building);
        QVERIFY(building() == *direct.building);
        QCOMPARE(building().floors.size(), std::size_t{2});
        checkAllListed(direct.diagnostics);
        checkLinkedIssue(QStringLiteral("indoorgml-stairs-as-room"), "F1-R103", "F1", QStringLiteral("two-storey.gml · R103"));
        checkLinkedIssue(QStringLiteral("indoorgml-door-from-transition"), "F1-door-T102", "F1", QStringLiteral("two-storey.gml · T102"));
        const auto door = findElement(building(), "F1-door-T102");
        QCOMPARE(std::get<Door>(door->value).width, 1.2);
    }

    void dxfWithLayers() {
        ImportRequest request;
        request.format = ImportFormat::Dxf;
        request.path = kData + QStringLiteral("/dxf/office-r2000.dxf");
        request.dxf.layersFile = (kData + QStringLiteral("/dxf/office-r2000-layers.json")).toStdString();
        request.dxf.wallThickness = 0.15;
        QVERIFY(m_window->importBuilding(request));
        const ImportResult direct = importDxf(request.path.toStdString(), request.dxf);
        QVERIFY(direct.building);
        QVERIFY(building() == *direct.building);
        QCOMPARE(building().floors.size(), std::size_t{1});
        QCOMPARE(building().floors[0].walls.size(), std::size_t{6});
        checkAllListed(direct.diagnostics);
        // The unmapped annotation layer: the row names the DXF entity it starts from.
        QTreeWidgetItem* row = issueRow(QStringLiteral("dxf-unmapped-layer"));
        QVERIFY(row);
        QVERIFY2(row->text(IssuesPanel::kSource).contains(QStringLiteral("office-r2000.dxf")), qPrintable(row->text(IssuesPanel::kSource)));
        // Without a layers mapping the importer refuses, and the open building stays.
        ImportRequest noLayers = request;
        noLayers.dxf.layersFile.clear();
        const Building before = building();
        QString text;
        closeNextMessageBox(text);
        QVERIFY(!m_window->importBuilding(noLayers));
        QVERIFY(building() == before);
        QVERIFY2(text.contains(QStringLiteral("layers")), qPrintable(text));
    }

    void importNotesStayUntilAnotherBuildingIsSet() {
        QVERIFY(m_window->importGeoJsonPath(kData + QStringLiteral("/geojson/imdf-venue")));
        QCOMPARE(issues()->importIssues().size(), std::size_t{1});
        // Live validation after an edit keeps them.
        m_window->document()->undoStack()->clear();
        issues()->setDiagnostics(m_window->document()->diagnostics());
        QVERIFY(issueRow(QStringLiteral("imdf-not-imported")));
        m_window->setDocument(std::make_unique<Document>());
        QVERIFY(issues()->importIssues().empty());
        QVERIFY(!issueRow(QStringLiteral("imdf-not-imported")));
    }

    void failedImportChangesNothing() {
        const Building before = building();
        ImportRequest request;
        request.format = ImportFormat::GeoJson;
        request.path = kData + QStringLiteral("/geojson/broken-geometry.geojson");
        QString text;
        closeNextMessageBox(text);
        QVERIFY(!m_window->importBuilding(request));
        QVERIFY(building() == before);
        QVERIFY2(text.contains(QStringLiteral("element 'bowtie' at /features/1/geometry/coordinates/0")), qPrintable(text));
    }

    // Walks go into the open building as one undoable step; their notes link to the walks.
    void ilcWalksIntoTheOpenBuilding() {
        const QString site = kData + QStringLiteral("/ilc/site");
        ImportRequest layout;
        layout.format = ImportFormat::IlcLayout;
        layout.path = site;
        QVERIFY(m_window->importBuilding(layout));
        const Building before = building();
        QVERIFY(before.walks.empty());
        const int undoBefore = m_window->document()->undoStack()->count();

        // One error (walk_empty.txt is empty) and nothing is added, as with the subcommand.
        ImportRequest walks;
        walks.format = ImportFormat::IlcWalks;
        walks.path = site + QStringLiteral("/F1/path_data_files");
        QString text;
        closeNextMessageBox(text);
        QVERIFY(!m_window->importBuilding(walks));
        QVERIFY(building() == before);
        QVERIFY2(text.contains(QStringLiteral("error [io] element 'walk-walk_empty'")), qPrintable(text));
        QVERIFY2(text.contains(QStringLiteral("is empty")), qPrintable(text));
        QCOMPARE(m_window->document()->undoStack()->count(), undoBefore);

        // One damaged file: its walk is added with the importer's warning, which shows it.
        walks.path = site + QStringLiteral("/F1/path_data_files/walk_damaged.txt");
        QVERIFY(m_window->importBuilding(walks));
        const ImportResult direct = importIlcWalks(before, {walks.path.toStdString()}, walks.walks);
        QVERIFY(direct.building);
        QVERIFY(building() == *direct.building);
        QCOMPARE(building().walks.size(), std::size_t{1});
        QCOMPARE(m_window->document()->undoStack()->count(), undoBefore + 1);
        checkAllListed(direct.diagnostics);
        checkLinkedIssue(QStringLiteral("ilc-walk-skipped-lines"), "walk-walk_damaged", "F1",
                         QStringLiteral("walk_damaged.txt · walk-walk_damaged · line 16"));
        // Undo takes the walks out again.
        m_window->document()->undoStack()->undo();
        QVERIFY(building() == before);
    }

    // The dialog reads every option into the importer's options, as the subcommand's flags do.
    void dialogGivesTheOptionsOfItsSubcommand() {
        ImportDialog dialog(ImportFormat::GeoJson);
        auto* ok = dialog.findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok);
        QVERIFY(!ok->isEnabled());
        dialog.setPath(kData + QStringLiteral("/geojson/utm32n-office.geojson"));
        QVERIFY(ok->isEnabled());
        dialog.findChild<QLineEdit*>(QStringLiteral("--name"))->setText(QStringLiteral("Office"));
        dialog.findChild<QComboBox*>(QStringLiteral("--crs"))->setCurrentIndex(3);
        auto* epsg = dialog.findChild<QSpinBox*>(QStringLiteral("epsg"));
        QVERIFY(epsg->isEnabled());
        epsg->setValue(32633);
        dialog.findChild<QDoubleSpinBox*>(QStringLiteral("--floor-height"))->setValue(3.2);
        dialog.findChild<QCheckBox*>(QStringLiteral("--no-walls"))->setChecked(false);
        dialog.findChild<QComboBox*>(QStringLiteral("--wall-material"))->setCurrentText(QStringLiteral("concrete"));
        dialog.findChild<QDoubleSpinBox*>(QStringLiteral("--wall-thickness"))->setValue(0.25);
        dialog.findChild<QLineEdit*>(QStringLiteral("--floor-property"))->setText(QStringLiteral("storey"));
        dialog.findChild<QLineEdit*>(QStringLiteral("--mapping"))->setText(QStringLiteral("map.json"));
        auto* snap = dialog.findChild<QDoubleSpinBox*>(QStringLiteral("--snap-tolerance"));
        snap->setValue(7.0);  // beyond the subcommand's 1 m: held at it
        QCOMPARE(snap->value(), 1.0);
        const ImportRequest request = dialog.request();
        QCOMPARE(request.format, ImportFormat::GeoJson);
        QCOMPARE(request.path, kData + QStringLiteral("/geojson/utm32n-office.geojson"));
        QCOMPARE(request.geoJson.buildingName, std::string("Office"));
        QCOMPARE(request.geoJson.crs, GeoJsonCrs::Epsg);
        QCOMPARE(request.geoJson.epsgCode, 32633);
        QCOMPARE(request.geoJson.floorHeight, 3.2);
        QVERIFY(!request.geoJson.makeWalls);
        QCOMPARE(request.geoJson.wallMaterial, WallMaterial::Concrete);
        QCOMPARE(request.geoJson.wallThickness, 0.25);
        QCOMPARE(request.geoJson.floorProperty, std::string("storey"));
        QCOMPARE(request.geoJson.mappingFile, std::string("map.json"));
        QCOMPARE(request.geoJson.snapTolerance, 1.0);
        // Untouched, each option keeps the importer's default.
        const ImportRequest defaults = ImportDialog(ImportFormat::Osm).request();
        const OsmImportOptions osm;
        QCOMPARE(defaults.osm.building, osm.building);
        QCOMPARE(defaults.osm.floorHeight, osm.floorHeight);
        QCOMPARE(defaults.osm.wallMaterial, osm.wallMaterial);
        QCOMPARE(defaults.osm.outerWallMaterial, osm.outerWallMaterial);
        QCOMPARE(defaults.osm.wallThickness, osm.wallThickness);
        QCOMPARE(defaults.osm.doorWidth, osm.doorWidth);
        QCOMPARE(defaults.osm.snapTolerance, osm.snapTolerance);
        // The DXF dialog: the layers mapping and the subcommand's options, its defaults untouched.
        ImportDialog dxfDialog(ImportFormat::Dxf);
        dxfDialog.setPath(kData + QStringLiteral("/dxf/office-r2000.dxf"));
        dxfDialog.findChild<QLineEdit*>(QStringLiteral("--layers"))->setText(QStringLiteral("layers.json"));
        dxfDialog.findChild<QDoubleSpinBox*>(QStringLiteral("--wall-thickness"))->setValue(0.2);
        const ImportRequest dxf = dxfDialog.request();
        const DxfImportOptions dxfDefaults;
        QCOMPARE(dxf.format, ImportFormat::Dxf);
        QCOMPARE(dxf.dxf.layersFile, std::string("layers.json"));
        QCOMPARE(dxf.dxf.wallThickness, 0.2);
        QCOMPARE(dxf.dxf.floorHeight, dxfDefaults.floorHeight);
        QCOMPARE(dxf.dxf.wallMaterial, dxfDefaults.wallMaterial);
        QCOMPARE(dxf.dxf.snapTolerance, dxfDefaults.snapTolerance);
    }

    // File > Import ILC walks…: no save question (the open building stays), the options read.
    void walkMenuDialogAndImport() {
        ImportRequest layout;
        layout.format = ImportFormat::IlcLayout;
        layout.path = kData + QStringLiteral("/ilc/site");
        QVERIFY(m_window->importBuilding(layout));
        const Building before = building();
        const QString folder = kData + QStringLiteral("/ilc/site/B1/path_data_files");
        bool filled = false;
        QTimer::singleShot(0, [&] {
            auto* dialog = qobject_cast<ImportDialog*>(QApplication::activeModalWidget());
            QVERIFY(dialog);  // no save question first, though the building is unsaved: it stays open
            QCOMPARE(dialog->windowTitle(), QStringLiteral("Import ILC walks"));
            dialog->findChild<QLineEdit*>(QStringLiteral("path"))->setText(folder);
            dialog->findChild<QDoubleSpinBox*>(QStringLiteral("--phone-height"))->setValue(1.5);
            dialog->findChild<QSpinBox*>(QStringLiteral("--max-reading-age"))->setValue(10);
            saveGrab(dialog, "import-ilc-walks-dialog.png");
            filled = true;
            dialog->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok)->click();
        });
        m_window->findChild<QAction*>(QStringLiteral("import-ilc-walks"))->trigger();
        QVERIFY(filled);
        IlcWalkOptions options;
        options.phoneHeight = 1.5;
        options.maxReadingAgeMs = 10;
        const ImportResult direct = importIlcWalks(before, {folder.toStdString() + "/walk_b1.txt"}, options);
        QVERIFY(direct.building);
        QVERIFY(building() == *direct.building);
        QCOMPARE(building().walks.front().phoneHeight, 1.5);
        checkAllListed(direct.diagnostics);
        checkLinkedIssue(QStringLiteral("ilc-walk-stale-readings"), "walk-walk_b1", "B1", QStringLiteral("import: path_data_files · walk-walk_b1"));
    }

    // File > Import OpenStreetMap indoor…, its dialog filled in and accepted as a user would.
    void menuDialogAndImport() {
        QTemporaryDir dir;
        const QString path = wideDoorOsm(dir);
        QVERIFY(!path.isEmpty());
        bool filled = false;
        QTimer::singleShot(0, [&] {
            auto* dialog = qobject_cast<ImportDialog*>(QApplication::activeModalWidget());
            QVERIFY(dialog);
            QCOMPARE(dialog->windowTitle(), QStringLiteral("Import OpenStreetMap indoor"));
            dialog->findChild<QLineEdit*>(QStringLiteral("path"))->setText(path);
            dialog->findChild<QLineEdit*>(QStringLiteral("--building"))->setText(QStringLiteral("way/100"));
            dialog->findChild<QComboBox*>(QStringLiteral("--outer-wall-material"))->setCurrentText(QStringLiteral("brick"));
            saveGrab(dialog, "import-osm-dialog.png");
            filled = true;
            dialog->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok)->click();
        });
        m_window->findChild<QAction*>(QStringLiteral("import-osm"))->trigger();
        QVERIFY(filled);
        OsmImportOptions options;
        options.building = "way/100";
        options.outerWallMaterial = WallMaterial::Brick;
        const ImportResult direct = importOsm(path.toStdString(), options);
        QVERIFY(direct.building);
        QVERIFY(building() == *direct.building);
        checkLinkedIssue(QStringLiteral("osm-door-narrowed"), "L0-door-n1000", "L0", QStringLiteral("node/1000"));
        saveGrab(m_window.get(), "import-osm-issues.png");
    }
};

QTEST_MAIN(EditorImportTest)
#include "test_editor_import.moc"
