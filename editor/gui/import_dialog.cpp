// SPDX-License-Identifier: GPL-3.0-or-later
#include "gui/import_dialog.hpp"

#include <libfloor/model/enum_names.hpp>

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

#include <algorithm>
#include <array>
#include <utility>

namespace libfloor::editor {
namespace {

// The mapcompiler's limits (command_import_*.cpp): lengths above 0 up to 5 m, floor heights up
// to 100 m, snapping from 0 to 1 m.
constexpr double kAboveZero = 0.001;
constexpr double kMaxLength = 5.0;
constexpr double kMaxFloorHeight = 100.0;
constexpr double kMaxSnap = 1.0;
constexpr double kMaxPhoneHeight = 3.0;       // command_import_ilc_walks.cpp
constexpr int kMaxReadingAgeMs = 3'600'000;   // the subcommand has no upper limit; an hour is far beyond any scan

// Which CRS entry means what; the EPSG code box is enabled for the last.
constexpr std::array<std::pair<const char*, GeoJsonCrs>, 4> kCrsChoices{{
    {"the file's crs member, else WGS-84", GeoJsonCrs::FromFile},
    {"wgs84: RFC 7946 longitude/latitude", GeoJsonCrs::Wgs84},
    {"local: metres, taken as they are", GeoJsonCrs::Local},
    {"EPSG code: a projected CRS", GeoJsonCrs::Epsg},
}};

}  // namespace

ImportDialog::ImportDialog(ImportFormat format, QWidget* parent) : QDialog(parent), m_format(format) {
    const ImporterInfo& info = importerInfo(format);
    setWindowTitle(QStringLiteral("Import %1").arg(QString::fromLatin1(info.name)));
    setObjectName(QString::fromLatin1(info.objectName));
    auto* layout = new QVBoxLayout(this);
    const QString outcome = info.addsToOpenBuilding
                                ? QStringLiteral("the walks are added to the open building (Undo removes them)")
                                : QStringLiteral("the building opens as a new, unsaved floorplan");
    auto* about = new QLabel(QStringLiteral("The options of <tt>mapcompiler %1</tt>; %2 and the importer's notes go to the "
                                            "Issues panel.")
                                 .arg(QString::fromLatin1(info.command), outcome));
    about->setWordWrap(true);
    layout->addWidget(about);
    m_form = new QFormLayout;
    layout->addLayout(m_form);

    m_path = new QLineEdit;
    m_path->setObjectName(QStringLiteral("path"));
    m_path->setMinimumWidth(320);  // room for a path, not just its end
    auto* browseButton = new QPushButton(QStringLiteral("Browse…"));
    connect(browseButton, &QPushButton::clicked, this, &ImportDialog::browse);
    auto* pathRow = new QHBoxLayout;
    pathRow->addWidget(m_path, 1);
    pathRow->addWidget(browseButton);
    m_form->addRow(info.addsToOpenBuilding ? QStringLiteral("Walk folder or file")
                   : info.pathIsFolder     ? QStringLiteral("Folder")
                                           : QStringLiteral("File"),
                   pathRow);

    switch (format) {
    case ImportFormat::IlcLayout: {
        const IlcLayoutOptions defaults;
        addName("the site folder's name");
        addMaterial("--unit-wall-material", "Unit wall material", defaults.unitWallMaterial, "Material of the walls around units");
        addLength("--unit-wall-thickness", "Unit wall thickness", defaults.unitWallThickness, kAboveZero, kMaxLength,
                  "Thickness of unit walls, metres");
        addLength("--floor-height", "Floor height", defaults.floorHeight, kAboveZero, kMaxFloorHeight,
                  "Floor-to-floor height, metres");
        addFlag("--units-walkable", "Units walkable", defaults.unitsWalkable, "Mark the units (shops) as walkable rooms");
        addLength("--snap-tolerance", "Snap tolerance", defaults.snapTolerance, 0.0, kMaxSnap,
                  "Corners of a floor closer than this become one point, metres (0: none)");
        break;
    }
    case ImportFormat::GeoJson:
    case ImportFormat::ImdfFolder: {
        const GeoJsonImportOptions defaults;
        addName("the IMDF venue's name, else the file name");
        addCrs();
        addLength("--floor-height", "Floor height", defaults.floorHeight, kAboveZero, kMaxFloorHeight,
                  "Floor-to-floor height, metres (elevation = ordinal x height)");
        // The subcommand's --no-walls, asked the positive way round.
        addFlag("--no-walls", "Walls along boundaries", defaults.makeWalls,
                "Make walls along unit and room boundaries (without them openings make no doors)");
        addMaterial("--wall-material", "Wall material", defaults.wallMaterial, "Material of the walls made along boundaries");
        addLength("--wall-thickness", "Wall thickness", defaults.wallThickness, kAboveZero, kMaxLength, "Thickness of those walls, metres");
        addText("--floor-property", "Floor property", "level, floor, level_id or ordinal",
                "Plain GeoJSON: the property naming a feature's floor");
        addFile("--mapping", "Mapping file", "Mapping (*.json)",
                "Plain GeoJSON: a JSON file saying which property and values mean wall, door, window, room, corridor, "
                "stair, elevator, furniture, outline or ignore");
        addLength("--snap-tolerance", "Snap tolerance", defaults.snapTolerance, 0.0, kMaxSnap,
                  "Corners of a floor closer than this become one point, metres (0: none)");
        break;
    }
    case ImportFormat::Osm: {
        const OsmImportOptions defaults;
        addText("--building", "Building", "the one holding the indoor features",
                "The building outline to import: way/<id> or relation/<id>");
        addName("the building's name tag, else the file name");
        addLength("--floor-height", "Floor height", defaults.floorHeight, kAboveZero, kMaxFloorHeight,
                  "Floor-to-floor height, metres (elevation = level x height)");
        addMaterial("--wall-material", "Wall material", defaults.wallMaterial, "Material of the walls along rooms and corridors");
        addMaterial("--outer-wall-material", "Outer wall material", defaults.outerWallMaterial,
                    "Material of the walls along the building outline");
        addLength("--wall-thickness", "Wall thickness", defaults.wallThickness, kAboveZero, kMaxLength, "Thickness of those walls, metres");
        addLength("--door-width", "Door width", defaults.doorWidth, kAboveZero, kMaxLength, "Width of doors without a width tag, metres");
        addLength("--snap-tolerance", "Snap tolerance", defaults.snapTolerance, 0.0, kMaxSnap,
                  "Corners closer than this become one point, metres (0: none)");
        break;
    }
    case ImportFormat::IndoorGml: {
        const IndoorGmlImportOptions defaults;
        addName("the document's gml:name, else the file name");
        addMaterial("--wall-material", "Wall material", defaults.wallMaterial, "Material of the walls along the cells");
        addLength("--wall-thickness", "Wall thickness", defaults.wallThickness, kAboveZero, kMaxLength, "Thickness of those walls, metres");
        addLength("--door-width", "Door width", defaults.doorWidth, kAboveZero, kMaxLength,
                  "Width of doors made where a bare transition crosses a wall, metres");
        addLength("--storey-tolerance", "Storey tolerance", defaults.storeyTolerance, kAboveZero, kMaxLength,
                  "Cells whose floors lie this close in height share a storey, metres");
        addLength("--snap-tolerance", "Snap tolerance", defaults.snapTolerance, 0.0, kMaxSnap,
                  "Corners closer than this become one point, metres (0: none)");
        break;
    }
    case ImportFormat::Dxf: {
        const DxfImportOptions defaults;
        addFile("--layers", "Layers mapping", "Layers mapping (*.json)",
                "A JSON file mapping layer names onto wall, door, window, room, corridor, stair, elevator, furniture, "
                "outline or ignore (required)");
        addName("the file name");
        addLength("--floor-height", "Floor height", defaults.floorHeight, kAboveZero, kMaxFloorHeight,
                  "Height of the drawing's floor, metres");
        addMaterial("--wall-material", "Wall material", defaults.wallMaterial, "Material of the walls");
        addLength("--wall-thickness", "Wall thickness", defaults.wallThickness, kAboveZero, kMaxLength,
                  "Thickness of walls drawn as lines, and the depth of door blocks, metres");
        addLength("--snap-tolerance", "Snap tolerance", defaults.snapTolerance, 0.0, kMaxSnap,
                  "Corners closer than this become one point, metres (0: none)");
        break;
    }
    case ImportFormat::IlcWalks: {
        const IlcWalkOptions defaults;
        addLength("--phone-height", "Phone height", defaults.phoneHeight, 0.0, kMaxPhoneHeight,
                  "Height of the phone above the floor, metres");
        addFlag("--readings-at-last-seen", "Readings at last seen", defaults.readingsAtLastSeen,
                "Place every Wi-Fi reading at its own last-seen time and drop cached copies (default: at its scan's time)");
        addMilliseconds("--max-reading-age", "Max reading age", defaults.maxReadingAgeMs,
                        "Drop a reading last heard more than this many ms before its scan (a cached copy); 0 keeps all");
        break;
    }
    }

    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
    QPushButton* ok = buttons->button(QDialogButtonBox::Ok);
    ok->setText(QStringLiteral("Import"));
    ok->setEnabled(false);
    connect(m_path, &QLineEdit::textChanged, ok, [ok](const QString& text) { ok->setEnabled(!text.trimmed().isEmpty()); });
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    layout->addWidget(buttons);
}

void ImportDialog::setPath(const QString& path) { m_path->setText(path); }

void ImportDialog::browse() {
    const ImporterInfo& info = importerInfo(m_format);
    const QString chosen =
        info.pathIsFolder
            ? QFileDialog::getExistingDirectory(this, windowTitle(), m_path->text())
            : QFileDialog::getOpenFileName(this, windowTitle(), m_path->text(), QString::fromLatin1(info.fileFilter));
    if (!chosen.isEmpty()) m_path->setText(chosen);
}

void ImportDialog::addName(const char* defaultText) {
    addText("--name", "Building name", defaultText, "Building name");
}

QDoubleSpinBox* ImportDialog::addLength(const char* option, const char* label, double value, double minimum, double maximum,
                                        const char* help) {
    auto* box = new QDoubleSpinBox;
    box->setDecimals(3);
    box->setRange(minimum, maximum);
    box->setSingleStep(0.01);
    box->setSuffix(QStringLiteral(" m"));
    box->setValue(value);
    box->setObjectName(QString::fromLatin1(option));
    box->setToolTip(QStringLiteral("%1 (%2)").arg(QString::fromLatin1(help), QString::fromLatin1(option)));
    m_form->addRow(QString::fromLatin1(label), box);
    m_options[option] = box;
    return box;
}

QSpinBox* ImportDialog::addMilliseconds(const char* option, const char* label, std::int64_t value, const char* help) {
    auto* box = new QSpinBox;
    box->setRange(0, kMaxReadingAgeMs);
    box->setSingleStep(100);
    box->setSuffix(QStringLiteral(" ms"));
    box->setValue(int(value));
    box->setObjectName(QString::fromLatin1(option));
    box->setToolTip(QStringLiteral("%1 (%2)").arg(QString::fromLatin1(help), QString::fromLatin1(option)));
    m_form->addRow(QString::fromLatin1(label), box);
    m_options[option] = box;
    return box;
}

QComboBox* ImportDialog::addMaterial(const char* option, const char* label, WallMaterial value, const char* help) {
    auto* box = new QComboBox;
    for (const std::string_view name : enumNames<WallMaterial>()) box->addItem(QString::fromUtf8(name.data(), qsizetype(name.size())));
    const std::string_view current = toString(value);
    box->setCurrentText(QString::fromUtf8(current.data(), qsizetype(current.size())));
    box->setObjectName(QString::fromLatin1(option));
    box->setToolTip(QStringLiteral("%1 (%2)").arg(QString::fromLatin1(help), QString::fromLatin1(option)));
    m_form->addRow(QString::fromLatin1(label), box);
    m_options[option] = box;
    return box;
}

QCheckBox* ImportDialog::addFlag(const char* option, const char* label, bool value, const char* help) {
    auto* box = new QCheckBox;
    box->setChecked(value);
    box->setObjectName(QString::fromLatin1(option));
    box->setToolTip(QStringLiteral("%1 (%2)").arg(QString::fromLatin1(help), QString::fromLatin1(option)));
    m_form->addRow(QString::fromLatin1(label), box);
    m_options[option] = box;
    return box;
}

QLineEdit* ImportDialog::addText(const char* option, const char* label, const char* placeholder, const char* help) {
    auto* edit = new QLineEdit;
    edit->setPlaceholderText(QStringLiteral("default: %1").arg(QString::fromLatin1(placeholder)));
    edit->setObjectName(QString::fromLatin1(option));
    edit->setToolTip(QStringLiteral("%1 (%2)").arg(QString::fromLatin1(help), QString::fromLatin1(option)));
    m_form->addRow(QString::fromLatin1(label), edit);
    m_options[option] = edit;
    return edit;
}

QLineEdit* ImportDialog::addFile(const char* option, const char* label, const char* filter, const char* help) {
    auto* edit = new QLineEdit;
    edit->setPlaceholderText(QStringLiteral("none"));
    edit->setObjectName(QString::fromLatin1(option));
    edit->setToolTip(QStringLiteral("%1 (%2)").arg(QString::fromLatin1(help), QString::fromLatin1(option)));
    auto* browseButton = new QPushButton(QStringLiteral("Browse…"));
    connect(browseButton, &QPushButton::clicked, this, [this, edit, filter] {
        const QString chosen = QFileDialog::getOpenFileName(this, windowTitle(), edit->text(), QString::fromLatin1(filter));
        if (!chosen.isEmpty()) edit->setText(chosen);
    });
    auto* row = new QHBoxLayout;
    row->addWidget(edit, 1);
    row->addWidget(browseButton);
    m_form->addRow(QString::fromLatin1(label), row);
    m_options[option] = edit;
    return edit;
}

void ImportDialog::addCrs() {
    m_crs = new QComboBox;
    m_crs->setObjectName(QStringLiteral("--crs"));
    for (const auto& choice : kCrsChoices) m_crs->addItem(QString::fromLatin1(choice.first));
    m_crs->setToolTip(QStringLiteral("Coordinates of the file (--crs)"));
    m_epsg = new QSpinBox;
    m_epsg->setObjectName(QStringLiteral("epsg"));
    m_epsg->setRange(1, 999999);
    m_epsg->setValue(32632);  // UTM 32N, the example of the subcommand's help
    m_epsg->setPrefix(QStringLiteral("EPSG:"));
    m_epsg->setEnabled(false);
    connect(m_crs, &QComboBox::currentIndexChanged, m_epsg,
            [this](int index) { m_epsg->setEnabled(kCrsChoices[std::size_t(index)].second == GeoJsonCrs::Epsg); });
    auto* row = new QHBoxLayout;
    row->addWidget(m_crs, 1);
    row->addWidget(m_epsg);
    m_form->addRow(QStringLiteral("Coordinates"), row);
}

double ImportDialog::length(const char* option) const { return static_cast<QDoubleSpinBox*>(m_options.at(option))->value(); }

std::int64_t ImportDialog::milliseconds(const char* option) const {
    return static_cast<QSpinBox*>(m_options.at(option))->value();
}

WallMaterial ImportDialog::material(const char* option) const {
    const std::string name = static_cast<QComboBox*>(m_options.at(option))->currentText().toStdString();
    return enumFromString<WallMaterial>(name).value_or(WallMaterial::Drywall);  // the box lists only known names
}

bool ImportDialog::flag(const char* option) const { return static_cast<QCheckBox*>(m_options.at(option))->isChecked(); }

std::string ImportDialog::text(const char* option) const {
    return static_cast<QLineEdit*>(m_options.at(option))->text().trimmed().toStdString();
}

ImportRequest ImportDialog::request() const {
    ImportRequest request;
    request.format = m_format;
    request.path = m_path->text().trimmed();
    switch (m_format) {
    case ImportFormat::IlcLayout:
        request.ilc.buildingName = text("--name");
        request.ilc.unitWallMaterial = material("--unit-wall-material");
        request.ilc.unitWallThickness = length("--unit-wall-thickness");
        request.ilc.floorHeight = length("--floor-height");
        request.ilc.unitsWalkable = flag("--units-walkable");
        request.ilc.snapTolerance = length("--snap-tolerance");
        break;
    case ImportFormat::GeoJson:
    case ImportFormat::ImdfFolder:
        request.geoJson.buildingName = text("--name");
        request.geoJson.crs = kCrsChoices[std::size_t(std::max(0, m_crs->currentIndex()))].second;
        request.geoJson.epsgCode = request.geoJson.crs == GeoJsonCrs::Epsg ? m_epsg->value() : 0;
        request.geoJson.floorHeight = length("--floor-height");
        request.geoJson.makeWalls = flag("--no-walls");
        request.geoJson.wallMaterial = material("--wall-material");
        request.geoJson.wallThickness = length("--wall-thickness");
        request.geoJson.floorProperty = text("--floor-property");
        request.geoJson.mappingFile = text("--mapping");
        request.geoJson.snapTolerance = length("--snap-tolerance");
        break;
    case ImportFormat::Osm:
        request.osm.building = text("--building");
        request.osm.buildingName = text("--name");
        request.osm.floorHeight = length("--floor-height");
        request.osm.wallMaterial = material("--wall-material");
        request.osm.outerWallMaterial = material("--outer-wall-material");
        request.osm.wallThickness = length("--wall-thickness");
        request.osm.doorWidth = length("--door-width");
        request.osm.snapTolerance = length("--snap-tolerance");
        break;
    case ImportFormat::IndoorGml:
        request.indoorGml.buildingName = text("--name");
        request.indoorGml.wallMaterial = material("--wall-material");
        request.indoorGml.wallThickness = length("--wall-thickness");
        request.indoorGml.doorWidth = length("--door-width");
        request.indoorGml.storeyTolerance = length("--storey-tolerance");
        request.indoorGml.snapTolerance = length("--snap-tolerance");
        break;
    case ImportFormat::Dxf:
        request.dxf.layersFile = text("--layers");
        request.dxf.buildingName = text("--name");
        request.dxf.floorHeight = length("--floor-height");
        request.dxf.wallMaterial = material("--wall-material");
        request.dxf.wallThickness = length("--wall-thickness");
        request.dxf.snapTolerance = length("--snap-tolerance");
        break;
    case ImportFormat::IlcWalks:
        request.walks.phoneHeight = length("--phone-height");
        request.walks.readingsAtLastSeen = flag("--readings-at-last-seen");
        request.walks.maxReadingAgeMs = milliseconds("--max-reading-age");
        break;
    }
    return request;
}

}  // namespace libfloor::editor
