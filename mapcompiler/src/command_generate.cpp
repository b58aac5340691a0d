// SPDX-License-Identifier: GPL-3.0-or-later
// `mapcompiler generate ... -o OUT`: a synthetic office building (libfloor::generateBuilding),
// the same bytes for the same options and seed.
#include "building_files.hpp"
#include "command_error.hpp"
#include "commands.hpp"
#include "output.hpp"

#include <libfloor/generate/building_generator.hpp>
#include <libfloor/validate/input_limits.hpp>

#include <CLI/CLI.hpp>

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace libfloor::cli {

namespace {

// Bounds that keep the generator's output to a size a phone can load and a run to seconds.
constexpr int kMaxFloors = 200;
constexpr int kMaxAccessPoints = 100000;
constexpr double kMinSide = 10.0;
constexpr double kMaxSide = 5000.0;

std::optional<double> parseLength(std::string_view text) {
    double value = 0.0;
    const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
    if (result.ec != std::errc{} || result.ptr != text.data() + text.size() || !std::isfinite(value)) return std::nullopt;
    return value;
}

class GenerateCommand : public Command {
public:
    CLI::App* declare(CLI::App& parent) override {
        CLI::App* app = parent.add_subcommand("generate", "Create a synthetic office building");
        app->add_option("--floors", m_options.floors, "Number of floors")->capture_default_str();
        app->add_option("--size", m_size, "Footprint WIDTHxDEPTH in metres, e.g. 100x60")->capture_default_str();
        app->add_option("--aps", m_options.accessPoints, "Number of Wi-Fi access points")->capture_default_str();
        app->add_option("--seed", m_options.seed, "Seed of the random generator")->capture_default_str();
        app->add_flag("--unknown-ap-positions", m_unknownApPositions,
                      "Leave the access point positions unknown (to be estimated from references)");
        app->add_option("-o,--output", m_output, "The *.floorplan.json to write")->required();
        return app;
    }

    void setup() override {
        if (m_options.floors < 1 || m_options.floors > kMaxFloors) {
            throw UsageError("generate: --floors must be between 1 and " + std::to_string(kMaxFloors) + ", not " +
                             std::to_string(m_options.floors));
        }
        if (m_options.accessPoints < 0 || m_options.accessPoints > kMaxAccessPoints) {
            throw UsageError("generate: --aps must be between 0 and " + std::to_string(kMaxAccessPoints) + ", not " +
                             std::to_string(m_options.accessPoints));
        }
        const std::size_t separator = m_size.find('x');
        const std::optional<double> width = separator == std::string::npos ? std::nullopt : parseLength(std::string_view(m_size).substr(0, separator));
        const std::optional<double> depth = separator == std::string::npos ? std::nullopt : parseLength(std::string_view(m_size).substr(separator + 1));
        if (!width || !depth) throw UsageError("generate: --size must look like WIDTHxDEPTH (e.g. 100x60), not '" + m_size + "'");
        for (const double side : {*width, *depth}) {
            if (side < kMinSide || side > kMaxSide) {
                throw UsageError("generate: each side of --size must be between " + formatNumber(kMinSide) + " and " +
                                 formatNumber(kMaxSide) + " m, not " + formatNumber(side));
            }
        }
        m_options.width = *width;
        m_options.depth = *depth;
        m_options.knownApPositions = !m_unknownApPositions;
        refuseBeyondInputLimits();
    }

    ExitCode run(Streams&) override {
        Building building;
        try {
            building = generateBuilding(m_options);
        } catch (const std::invalid_argument& error) {
            // The generator knows the limits that depend on several options at once (the
            // smallest width that still fits a core and rooms); its message names them.
            throw CommandFailure(ExitCode::UsageError, error.what());
        }
        // The exact counts: what the layout's bounds (setup) let through may still be beyond a limit.
        const std::vector<Diagnostic> beyond = checkInputLimits(building, m_limits);
        for (const Diagnostic& d : beyond) {
            if (d.severity != Severity::Error) continue;
            std::string message = d.message;
            if (!message.empty() && message.back() == '.') message.pop_back();
            throw CommandFailure(ExitCode::UsageError, "generate: --size " + m_size + ": " + message + " (" + d.code +
                                                           "); nothing written, a smaller --size gives fewer");
        }
        saveBuildingOrFail(building, m_output);
        return ExitCode::Ok;
    }

private:
    // What a build would refuse (docs/limits.md), known from the options before anything is
    // generated: the floor area exactly (each floor is the --size rectangle), the doors by the
    // layout's lower bound. The building's other counts stay far below their limits within
    // these two (a floor of 800 doors has about 900 walls and 50 points per polygon at most).
    void refuseBeyondInputLimits() const {
        const double area = m_options.width * m_options.depth;
        if (area > m_limits.maxFloorArea) {
            throw UsageError("generate: --size " + m_size + " gives floors of " + formatNumber(area) +
                             " m², more than the limit of " + formatNumber(m_limits.maxFloorArea) +
                             " m² per floor at the build's longest mesh edge of 2 m (floor-too-large, docs/limits.md)");
        }
        const std::size_t doors = leastDoorsPerFloor(m_options);
        if (doors > m_limits.maxDoorsPerFloor) {
            throw UsageError("generate: --size " + m_size + " gives every floor at least " + std::to_string(doors) +
                             " doors, more than the limit of " + std::to_string(m_limits.maxDoorsPerFloor) +
                             " per floor (floor-too-many-doors, docs/limits.md)");
        }
    }

    InputLimits m_limits;
    GeneratorOptions m_options;
    std::string m_size = "100x100";
    bool m_unknownApPositions = false;
    std::string m_output;
};

}  // namespace

std::unique_ptr<Command> makeGenerateCommand() { return std::make_unique<GenerateCommand>(); }

}  // namespace libfloor::cli
