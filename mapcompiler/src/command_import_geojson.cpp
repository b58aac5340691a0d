// SPDX-License-Identifier: GPL-3.0-or-later
// `mapcompiler import geojson PATH -o OUT`: a floorplan from indoor GeoJSON, either an IMDF
// folder / file or a plain FeatureCollection (libfloor::importGeoJson).
#include "building_files.hpp"
#include "command_error.hpp"
#include "commands.hpp"
#include "output.hpp"

#include <libfloor/import/geojson_import.hpp>
#include <libfloor/model/enum_names.hpp>

#include <CLI/CLI.hpp>

#include <cmath>
#include <filesystem>

namespace libfloor::cli {

namespace {

constexpr double kMaxWallThickness = 5.0;
constexpr double kMaxFloorHeight = 100.0;

class ImportGeoJsonCommand : public Command {
public:
    CLI::App* declare(CLI::App& parent) override {
        CLI::App* app = parent.add_subcommand("geojson", "Import indoor GeoJSON: an IMDF folder or file, or a FeatureCollection");
        app->add_option("path", m_path, "An IMDF folder (level.geojson, unit.geojson, ...) or one GeoJSON file")->required();
        app->add_option("-o,--output", m_output, "The *.floorplan.json to write")->required();
        app->add_option("--name", m_options.buildingName, "Building name (default: the IMDF venue's name, else the file name)");
        app->add_option("--floor-height", m_options.floorHeight, "Floor-to-floor height, metres (elevation = ordinal x height)")
            ->capture_default_str();
        app->add_flag("--no-walls", m_noWalls, "Make no walls along unit and room boundaries (openings then make no doors)");
        app->add_option("--wall-material", m_wallMaterial, "Material of the walls made along boundaries")->capture_default_str();
        app->add_option("--wall-thickness", m_options.wallThickness, "Thickness of those walls, metres")->capture_default_str();
        app->add_option("--crs", m_crs, "Coordinates: wgs84 (RFC 7946 lon/lat) or local (metres, taken as they are)")
            ->check(CLI::IsMember({"wgs84", "local"}))
            ->capture_default_str();
        app->add_option("--floor-property", m_options.floorProperty,
                        "Plain GeoJSON: the property naming a feature's floor (default: level, floor, level_id or ordinal)");
        return app;
    }

    void setup() override {
        const std::optional<WallMaterial> material = enumFromString<WallMaterial>(m_wallMaterial);
        if (!material) {
            std::string names;
            for (const std::string_view name : enumNames<WallMaterial>()) names += (names.empty() ? "" : ", ") + std::string(name);
            throw UsageError("import geojson: --wall-material '" + m_wallMaterial + "' is not one of " + names);
        }
        m_options.wallMaterial = *material;
        m_options.makeWalls = !m_noWalls;
        m_options.crs = m_crs == "local" ? GeoJsonCrs::Local : GeoJsonCrs::Wgs84;
        const double thickness = m_options.wallThickness;
        if (!std::isfinite(thickness) || thickness <= 0.0 || thickness > kMaxWallThickness) {
            throw UsageError("import geojson: --wall-thickness must be above 0 and at most " + formatNumber(kMaxWallThickness) +
                             " m, not " + formatNumber(thickness));
        }
        const double height = m_options.floorHeight;
        if (!std::isfinite(height) || height <= 0.0 || height > kMaxFloorHeight) {
            throw UsageError("import geojson: --floor-height must be above 0 and at most " + formatNumber(kMaxFloorHeight) +
                             " m, not " + formatNumber(height));
        }
    }

    ExitCode run(Streams& streams) override {
        std::error_code error;
        if (!std::filesystem::exists(m_path, error)) {
            throw CommandFailure(ExitCode::IoError, "cannot read " + m_path + ": no such file or folder");
        }
        ImportResult imported = importGeoJson(m_path, m_options);
        const Building building =
            requireBuilding(std::move(imported.building), imported.diagnostics, "import geojson", streams.err);
        saveBuildingOrFail(building, m_output);
        return ExitCode::Ok;
    }

private:
    std::string m_path;
    std::string m_output;
    std::string m_wallMaterial{toString(GeoJsonImportOptions{}.wallMaterial)};
    std::string m_crs{"wgs84"};
    bool m_noWalls = false;
    GeoJsonImportOptions m_options;
};

}  // namespace

std::unique_ptr<Command> makeImportGeoJsonCommand() { return std::make_unique<ImportGeoJsonCommand>(); }

}  // namespace libfloor::cli
