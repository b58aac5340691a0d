// SPDX-License-Identifier: GPL-3.0-or-later
// `mapcompiler survey FILE ... -o OUT`: adds synthetic reference measurements
// (libfloor::synthesizeReferences) to a floorplan, for trying the Wi-Fi models without a survey.
#include "building_files.hpp"
#include "command_error.hpp"
#include "commands.hpp"
#include "output.hpp"
#include "relative_paths.hpp"

#include <libfloor/generate/building_generator.hpp>
#include <libfloor/validate/validate.hpp>

#include <CLI/CLI.hpp>

#include <cmath>

namespace libfloor::cli {

namespace {

constexpr int kMaxReferences = 1000000;
constexpr int kMaxScansPerReference = 1000;
constexpr double kMaxNoiseDb = 100.0;

class SurveyCommand : public Command {
public:
    CLI::App* declare(CLI::App& parent) override {
        CLI::App* app = parent.add_subcommand("survey", "Add synthetic Wi-Fi reference measurements to a floorplan");
        app->add_option("file", m_file, "The *.floorplan.json to survey")->required();
        app->add_option("--count", m_options.count, "Reference measurements to add")->capture_default_str();
        app->add_option("--seed", m_options.seed, "Seed of the random generator")->capture_default_str();
        app->add_option("--noise", m_options.model.noiseSigma, "Standard deviation of the shadowing noise, dB")
            ->capture_default_str();
        app->add_option("--scans", m_options.scansPerReference, "Scans per reference measurement")->capture_default_str();
        app->add_option("-o,--output", m_output, "The *.floorplan.json to write (may be FILE)")->required();
        return app;
    }

    void setup() override {
        if (m_options.count < 1 || m_options.count > kMaxReferences) {
            throw UsageError("survey: --count must be between 1 and " + std::to_string(kMaxReferences) + ", not " +
                             std::to_string(m_options.count));
        }
        if (m_options.scansPerReference < 1 || m_options.scansPerReference > kMaxScansPerReference) {
            throw UsageError("survey: --scans must be between 1 and " + std::to_string(kMaxScansPerReference) +
                             ", not " + std::to_string(m_options.scansPerReference));
        }
        const double noise = m_options.model.noiseSigma;
        if (!std::isfinite(noise) || noise < 0.0 || noise > kMaxNoiseDb) {
            throw UsageError("survey: --noise must be between 0 and " + formatNumber(kMaxNoiseDb) + " dB, not " +
                             formatNumber(noise));
        }
    }

    ExitCode run(Streams& streams) override {
        Building building = loadBuildingOrFail(m_file, streams.err);
        // Synthesis needs sound geometry (walkable polygons, floors of the access points).
        std::vector<Diagnostic> diagnostics = validateBuilding(building);
        building = requireBuilding(std::move(building), diagnostics, m_file, streams.err);
        synthesizeReferences(building, m_options);
        relocateBackgrounds(building, m_file, m_output);
        saveBuildingOrFail(building, m_output);
        return ExitCode::Ok;
    }

private:
    std::string m_file;
    std::string m_output;
    SurveyOptions m_options;
};

}  // namespace

std::unique_ptr<Command> makeSurveyCommand() { return std::make_unique<SurveyCommand>(); }

}  // namespace libfloor::cli
