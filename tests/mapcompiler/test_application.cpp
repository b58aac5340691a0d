// SPDX-License-Identifier: GPL-3.0-or-later
// The command line run in-process: exit codes and where the output goes.
#include "application.hpp"

#include <libfloor/io/atomic_file.hpp>
#include <libfloor/io/floorplan_json.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

using namespace libfloor;
using namespace libfloor::cli;

namespace {

struct CliRun {
    int exitCode = -1;
    std::string out;
    std::string err;
};

CliRun runCli(std::vector<std::string> args) {
    args.insert(args.begin(), "mapcompiler");
    std::vector<const char*> argv;
    for (const std::string& arg : args) argv.push_back(arg.c_str());
    std::ostringstream out;
    std::ostringstream err;
    Streams streams{out, err};
    CliRun result;
    result.exitCode = runMapcompiler(static_cast<int>(argv.size()), argv.data(), streams);
    result.out = out.str();
    result.err = err.str();
    return result;
}

std::string scratchFile(const std::string& name) {
    const std::filesystem::path directory = std::filesystem::path(FLOOR_BINARY_DIR) / "tests" / "mapcompiler" / "scratch";
    std::filesystem::create_directories(directory);
    return (directory / name).string();
}

}  // namespace

TEST(Application, PrintsTheVersionOnStdout) {
    const CliRun result = runCli({"--version"});
    EXPECT_EQ(result.exitCode, 0);
    EXPECT_EQ(result.out.rfind("mapcompiler ", 0), 0u) << result.out;
    EXPECT_EQ(result.err, "");
}

TEST(Application, HelpListsTheExitCodes) {
    const CliRun result = runCli({"--help"});
    EXPECT_EQ(result.exitCode, 0);
    EXPECT_NE(result.out.find("Exit codes:"), std::string::npos);
    EXPECT_NE(result.out.find("4  unsupported format version"), std::string::npos);
    EXPECT_NE(result.out.find("validate"), std::string::npos);
}

TEST(Application, UsageErrorsExitWithTwoOnStderr) {
    for (const std::vector<std::string>& args :
         {std::vector<std::string>{}, {"frobnicate"}, {"validate"}, {"generate", "--floors", "x", "-o", "a.json"},
          {"generate", "--size", "10by10", "-o", "a.json"}, {"generate", "--floors", "0", "-o", "a.json"},
          {"import"}, {"import", "ilc", "dir", "-o", "a.json", "--unit-wall-material", "cheese"},
          {"format", "a.json", "--check", "-o", "b.json"}, {"survey", "a.json", "--count", "-1", "-o", "b.json"}}) {
        const CliRun result = runCli(args);
        EXPECT_EQ(result.exitCode, 2) << (args.empty() ? "(no arguments)" : args[0]);
        EXPECT_EQ(result.out, "");
        EXPECT_NE(result.err, "");
    }
}

TEST(Application, SetupTouchesNoFile) {
    // The usage error must win over the missing input: arguments are checked first.
    const CliRun result = runCli({"survey", "does-not-exist.floorplan.json", "--scans", "0", "-o", "b.json"});
    EXPECT_EQ(result.exitCode, 2);
}

TEST(Application, MissingFileIsAnIoError) {
    const CliRun info = runCli({"info", "does-not-exist.floorplan.json"});
    EXPECT_EQ(info.exitCode, 3);
    EXPECT_EQ(info.out, "");
    EXPECT_NE(info.err.find("does-not-exist.floorplan.json"), std::string::npos);

    const CliRun format = runCli({"format", "does-not-exist.floorplan.json", "--check"});
    EXPECT_EQ(format.exitCode, 3);
}

TEST(Application, GeneratedBuildingIsValidAndDescribed) {
    const std::string file = scratchFile("generated.floorplan.json");
    const CliRun generate = runCli({"generate", "--floors", "2", "--size", "40x30", "--aps", "4", "--seed", "5", "-o", file});
    ASSERT_EQ(generate.exitCode, 0) << generate.err;
    EXPECT_EQ(generate.out, "");

    const CliRun validate = runCli({"validate", file, "--json"});
    EXPECT_EQ(validate.exitCode, 0) << validate.out;
    const nlohmann::json report = nlohmann::json::parse(validate.out);
    EXPECT_TRUE(report.at("valid").get<bool>());
    EXPECT_EQ(report.at("errors").get<int>(), 0);

    const CliRun info = runCli({"info", file, "--json"});
    ASSERT_EQ(info.exitCode, 0) << info.err;
    const nlohmann::json described = nlohmann::json::parse(info.out);
    EXPECT_EQ(described.at("building").at("floors").size(), 2u);
    EXPECT_EQ(described.at("building").at("accessPoints").at("total").get<int>(), 4);

    const CliRun check = runCli({"format", file, "--check"});
    EXPECT_EQ(check.exitCode, 0) << check.err;
}

TEST(Application, FormatRewritesAndCheckNoticesTheDifference) {
    const std::string file = scratchFile("format.floorplan.json");
    ASSERT_EQ(runCli({"generate", "--floors", "1", "--size", "40x30", "--aps", "1", "-o", file}).exitCode, 0);
    const LoadResult loaded = loadFloorplan(file);
    ASSERT_TRUE(loaded.building.has_value());
    // The same document without indentation is valid but not canonical.
    const std::string compact = nlohmann::json::parse(serializeFloorplan(*loaded.building)).dump();
    ASSERT_TRUE(writeFileAtomically(file, compact));

    const CliRun check = runCli({"format", file, "--check"});
    EXPECT_EQ(check.exitCode, 1);
    EXPECT_EQ(check.out, "");
    EXPECT_NE(check.err.find("not in canonical form"), std::string::npos);

    const std::string copy = scratchFile("format-copy.floorplan.json");
    EXPECT_EQ(runCli({"format", file, "-o", copy}).exitCode, 0);
    EXPECT_EQ(runCli({"format", copy, "--check"}).exitCode, 0);
    EXPECT_EQ(runCli({"format", file, "--check"}).exitCode, 1);  // -o leaves the input alone
    EXPECT_EQ(runCli({"format", file}).exitCode, 0);
    EXPECT_EQ(runCli({"format", file, "--check"}).exitCode, 0);
}

TEST(Application, BrokenInputIsNeverOverwritten) {
    const std::string file = scratchFile("broken.floorplan.json");
    const std::string broken = "{ \"formatVersion\": 1, \"floors\": [ }";
    ASSERT_TRUE(writeFileAtomically(file, broken));
    const CliRun format = runCli({"format", file});
    EXPECT_EQ(format.exitCode, 1);
    EXPECT_EQ(readFile(file), broken);
    const CliRun survey = runCli({"survey", file, "-o", file});
    EXPECT_EQ(survey.exitCode, 1);
    EXPECT_EQ(readFile(file), broken);
}

TEST(Application, ImportWritesBackgroundsRelativeToTheOutput) {
    const std::filesystem::path site = std::filesystem::path(FLOOR_SOURCE_DIR) / "tests" / "data" / "ilc" / "site";
    if (!std::filesystem::exists(site / "F1" / "geojson_map.json")) GTEST_SKIP() << "no ILC fixtures in " << site;
    const std::filesystem::path output = std::filesystem::path(scratchFile("import")) / "nested" / "site.floorplan.json";
    std::filesystem::create_directories(output.parent_path());
    const CliRun result = runCli({"import", "ilc", (site / "B1").string(), (site / "F1").string(), "-o", output.string()});
    ASSERT_EQ(result.exitCode, 0) << result.err;
    const LoadResult loaded = loadFloorplan(output.string());
    ASSERT_TRUE(loaded.building.has_value());
    int backgrounds = 0;
    for (const Floor& floor : loaded.building->floors) {
        if (!floor.background) continue;
        ++backgrounds;
        const std::filesystem::path path(floor.background->path);
        EXPECT_TRUE(path.is_relative()) << path;
        EXPECT_TRUE(std::filesystem::exists(output.parent_path() / path)) << path;
    }
    EXPECT_EQ(backgrounds, 2);
}

TEST(Application, UnknownCommandIsNamed) {
    const CliRun result = runCli({"frobnicate"});
    EXPECT_EQ(result.exitCode, 2);
    EXPECT_NE(result.err.find("unknown command 'frobnicate'"), std::string::npos) << result.err;
}
