// SPDX-License-Identifier: GPL-3.0-or-later
// `mapcompiler import dxf FILE --layers MAPPING.json -o OUT`: a floorplan from an architect's
// ASCII DXF plan, its layers mapped onto walls, doors, rooms, ... (libfloor::importDxf).
#include "building_files.hpp"
#include "command_error.hpp"
#include "commands.hpp"
#include "output.hpp"
#include "wall_material_option.hpp"

#include <libfloor/import/dxf_import.hpp>
#include <libfloor/model/enum_names.hpp>

#include <CLI/CLI.hpp>

#include <cmath>
#include <filesystem>

namespace libfloor::cli {

namespace {

constexpr double kMaxWallThickness = 5.0;
constexpr double kMaxFloorHeight = 100.0;
constexpr double kMaxSnapTolerance = 1.0;

class ImportDxfCommand : public Command {
public:
    CLI::App* declare(CLI::App& parent) override {
        CLI::App* app = parent.add_subcommand("dxf", "Import an ASCII DXF plan (R12, R2000 or later) through a layers mapping");
        app->add_option("file", m_path, "The .dxf file")->required();
        app->add_option("--layers", m_options.layersFile,
                        "A JSON file mapping layer names onto wall, door, window, room, corridor, stair, elevator, "
                        "furniture, outline or ignore")
            ->required();
        app->add_option("-o,--output", m_output, "The *.floorplan.json to write")->required();
        app->add_option("--name", m_options.buildingName, "Building name (default: the file name)");
        app->add_option("--floor-height", m_options.floorHeight, "Height of the drawing's floor, metres")->capture_default_str();
        app->add_option("--wall-material", m_wallMaterial, "Material of the walls")->capture_default_str();
        app->add_option("--wall-thickness", m_options.wallThickness,
                        "Thickness of walls drawn as lines, and the depth of door blocks, metres")
            ->capture_default_str();
        app->add_option("--snap-tolerance", m_options.snapTolerance,
                        "Corners closer than this become one point, metres (0: none)")
            ->capture_default_str();
        return app;
    }

    void setup() override {
        m_options.wallMaterial = wallMaterialOrFail(m_wallMaterial, "import dxf", "--wall-material");
        const double thickness = m_options.wallThickness;
        if (!std::isfinite(thickness) || thickness <= 0.0 || thickness > kMaxWallThickness) {
            throw UsageError("import dxf: --wall-thickness must be above 0 and at most " + formatNumber(kMaxWallThickness) +
                             " m, not " + formatNumber(thickness));
        }
        const double snap = m_options.snapTolerance;
        if (!std::isfinite(snap) || snap < 0.0 || snap > kMaxSnapTolerance) {
            throw UsageError("import dxf: --snap-tolerance must be from 0 to " + formatNumber(kMaxSnapTolerance) + " m, not " +
                             formatNumber(snap));
        }
        const double height = m_options.floorHeight;
        if (!std::isfinite(height) || height <= 0.0 || height > kMaxFloorHeight) {
            throw UsageError("import dxf: --floor-height must be above 0 and at most " + formatNumber(kMaxFloorHeight) +
                             " m, not " + formatNumber(height));
        }
    }

    ExitCode run(Streams& streams) override {
        std::error_code error;
        for (const std::string& file : {m_path, m_options.layersFile}) {
            if (!std::filesystem::is_regular_file(file, error)) {
                throw CommandFailure(ExitCode::IoError, "cannot read " + file + ": no such file");
            }
        }
        ImportResult imported = importDxf(m_path, m_options);
        const Building building = requireBuilding(std::move(imported.building), imported.diagnostics, "import dxf", streams.err);
        saveBuildingOrFail(building, m_output);
        return ExitCode::Ok;
    }

private:
    std::string m_path;
    std::string m_output;
    std::string m_wallMaterial{toString(DxfImportOptions{}.wallMaterial)};
    DxfImportOptions m_options;
};

}  // namespace

std::unique_ptr<Command> makeImportDxfCommand() { return std::make_unique<ImportDxfCommand>(); }

}  // namespace libfloor::cli
