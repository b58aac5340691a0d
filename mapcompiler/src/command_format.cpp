// SPDX-License-Identifier: GPL-3.0-or-later
// `mapcompiler format FILE [-o OUT] [--check]`: rewrites a floorplan in its canonical form, so
// that files diff well; --check only tells (exit 1) whether the file is canonical, for CI.
#include "building_files.hpp"
#include "command_error.hpp"
#include "commands.hpp"
#include "relative_paths.hpp"

#include <libfloor/io/atomic_file.hpp>
#include <libfloor/io/floorplan_json.hpp>

#include <CLI/CLI.hpp>

namespace libfloor::cli {

namespace {

class FormatCommand : public Command {
public:
    CLI::App* declare(CLI::App& parent) override {
        CLI::App* app = parent.add_subcommand("format", "Rewrite a floorplan in canonical form");
        app->add_option("file", m_file, "The *.floorplan.json to format")->required();
        app->add_option("-o,--output", m_output, "Write here instead of rewriting FILE in place");
        app->add_flag("--check", m_check, "Write nothing; exit 1 when FILE is not in canonical form");
        return app;
    }

    void setup() override {
        if (m_check && !m_output.empty()) throw UsageError("format: --check writes nothing, so it takes no --output");
    }

    ExitCode run(Streams& streams) override {
        std::string readError;
        const std::optional<std::string> original = readFile(m_file, &readError);
        if (!original) throw CommandFailure(ExitCode::IoError, readError.empty() ? "cannot read " + m_file : readError);

        LoadResult loaded = parseFloorplan(*original);
        // Nothing is written unless the whole document was understood, so no data is lost.
        Building building = requireBuilding(std::move(loaded.building), loaded.diagnostics, m_file, streams.err);
        if (!m_output.empty()) relocateBackgrounds(building, m_file, m_output);
        const std::string canonical = serializeFloorplan(building);

        if (m_check) {
            if (canonical == *original) return ExitCode::Ok;
            streams.err << m_file << ": not in canonical form (run: mapcompiler format " << m_file << ")\n";
            return ExitCode::InvalidInput;
        }
        const std::string& target = m_output.empty() ? m_file : m_output;
        if (m_output.empty() && canonical == *original) return ExitCode::Ok;  // leave the file untouched
        std::string writeError;
        if (!writeFileAtomically(target, canonical, &writeError)) {
            throw CommandFailure(ExitCode::IoError, writeError.empty() ? "cannot write " + target : writeError);
        }
        return ExitCode::Ok;
    }

private:
    std::string m_file;
    std::string m_output;
    bool m_check = false;
};

}  // namespace

std::unique_ptr<Command> makeFormatCommand() { return std::make_unique<FormatCommand>(); }

}  // namespace libfloor::cli
