// SPDX-License-Identifier: GPL-3.0-or-later
// The JSON Schema accepts what the reader accepts: valid documents pass both, broken ones fail both.
#include "full_building.hpp"

#include <libfloor/io/atomic_file.hpp>
#include <libfloor/io/floorplan_json.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>
#include <unistd.h>

namespace libfloor {
namespace {

namespace fs = std::filesystem;

const char* kPython = "/usr/bin/python3";

struct SchemaRun {
    int exitCode = -1;
    std::map<std::string, std::string> verdictByFile;  // "valid" or the error line
    std::string output;
};

std::string verdictOf(const SchemaRun& run, const std::string& file) {
    const auto found = run.verdictByFile.find(file);
    return found == run.verdictByFile.end() ? std::string("no verdict for ") + file : found->second;
}

std::string shellQuote(const std::string& text) {
    std::string out = "'";
    for (char c : text) {
        if (c == '\'') out += "'\\''";
        else out += c;
    }
    return out + "'";
}

SchemaRun validateWithSchema(const std::vector<std::string>& files) {
    std::string command = std::string(kPython) + ' ' + shellQuote(FLOOR_SOURCE_DIR "/tests/libfloor/io/validate_schema.py") +
                          ' ' + shellQuote(FLOOR_SOURCE_DIR "/schemas/floorplan.schema.json");
    for (const std::string& file : files) command += ' ' + shellQuote(file);
    command += " 2>&1";
    SchemaRun run;
    std::FILE* pipe = ::popen(command.c_str(), "r");
    if (!pipe) return run;
    char buffer[4096];
    while (std::fgets(buffer, sizeof buffer, pipe)) run.output += buffer;
    const int status = ::pclose(pipe);
    run.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    std::istringstream lines(run.output);
    std::string line;
    while (std::getline(lines, line)) {
        for (const char* verdict : {"valid ", "invalid "}) {
            const std::string prefix = verdict;
            if (line.rfind(prefix, 0) != 0) continue;
            const std::string rest = line.substr(prefix.size());
            const std::size_t colon = rest.find(": ");
            run.verdictByFile[colon == std::string::npos ? rest : rest.substr(0, colon)] = line;
        }
    }
    return run;
}

class FloorplanSchema : public ::testing::Test {
protected:
    void SetUp() override {
        if (!fs::exists(kPython)) GTEST_SKIP() << kPython << " is not installed; cannot check the JSON Schema";
        const SchemaRun probe = validateWithSchema({});
        if (probe.exitCode == 3) GTEST_SKIP() << probe.output;
        ASSERT_EQ(probe.exitCode, 0) << probe.output;
        m_dir = fs::path(FLOOR_BINARY_DIR) / "test-io-tmp" / ("schema-" + std::to_string(static_cast<long>(::getpid())));
        fs::create_directories(m_dir);
    }
    void TearDown() override {
        if (!m_dir.empty()) fs::remove_all(m_dir);
    }

    std::string writeDocument(const std::string& name, const std::string& text) {
        const std::string path = (m_dir / (name + ".json")).string();
        EXPECT_TRUE(writeFileAtomically(path, text));
        return path;
    }

    fs::path m_dir;
};

TEST_F(FloorplanSchema, ValidDocumentsPassBoth) {
    const std::vector<std::pair<std::string, std::string>> documents{
        {"full", serializeFloorplan(test::makeFullBuilding())},
        {"minimal", test::kMinimalDocument},
        {"docs-example", test::docsExample()},
        {"float-version", R"({"formatVersion": 1.0, "id": "b"})"},
        {"sparse", R"({"formatVersion": 1, "id": "b",
            "floors": [{"id": "f0", "walls": [{"id": "w", "start": [0, 0], "end": [1, 0], "doors": [{"id": "d", "offset": 0.2}]}],
                        "background": {"path": "a.png"}}],
            "stairs": [{"id": "s", "lowerFloor": "f0", "upperFloor": "f1", "quads": [{"start": [0, 0, 0], "end": [1, 0, 1]}]}],
            "beacons": [{"id": "bc", "floor": "f0", "position": [0, 0, 0], "major": 7.0}],
            "georeference": {"correspondences": [{"latitude": 1, "longitude": 2, "local": [0, 0, 0]}]}})"},
    };
    std::vector<std::string> files;
    for (const auto& [name, text] : documents) {
        const LoadResult read = parseFloorplan(text);
        EXPECT_TRUE(read.building.has_value()) << name;
        files.push_back(writeDocument(name, text));
    }
    const SchemaRun run = validateWithSchema(files);
    ASSERT_EQ(run.exitCode, 0) << run.output;
    for (const std::string& file : files) EXPECT_EQ(verdictOf(run, file), "valid " + file) << run.output;
}

TEST_F(FloorplanSchema, BrokenDocumentsFailBoth) {
    const std::string wallHead = R"({"formatVersion": 1, "id": "b", "floors": [{"id": "f0", "walls": [)";
    const std::vector<std::pair<std::string, std::string>> documents{
        {"unknown-key", wallHead + R"({"id": "w", "start": [0, 0], "end": [1, 0], "tickness": 0.3}]}]})"},
        {"unknown-top-key", R"({"formatVersion": 1, "id": "b", "extra": 1})"},
        {"bad-enum", wallHead + R"({"id": "w", "start": [0, 0], "end": [1, 0], "material": "brik"}]}]})"},
        {"wrong-type", wallHead + R"({"id": "w", "start": [0, "0"], "end": [1, 0]}]}]})"},
        {"short-point", wallHead + R"({"id": "w", "start": [0], "end": [1, 0]}]}]})"},
        {"missing-id", wallHead + R"({"start": [0, 0], "end": [1, 0]}]}]})"},
        {"empty-id", wallHead + R"({"id": "", "start": [0, 0], "end": [1, 0]}]}]})"},
        {"missing-end", wallHead + R"({"id": "w", "start": [0, 0]}]}]})"},
        {"two-point-room", R"({"formatVersion": 1, "id": "b", "floors": [{"id": "f", "rooms": [{"id": "r", "points": [[0,0],[1,1]]}]}]})"},
        {"no-quads", R"({"formatVersion": 1, "id": "b", "stairs": [{"id": "s", "lowerFloor": "a", "upperFloor": "b", "quads": []}]})"},
        {"newer-version", R"({"formatVersion": 2, "id": "b"})"},
        {"no-version", R"({"id": "b"})"},
        {"string-version", R"({"formatVersion": "1", "id": "b"})"},
        {"major-range", R"({"formatVersion": 1, "id": "b", "beacons": [{"id": "x", "floor": "f", "position": [0,0,0], "major": 70000}]})"},
        {"fraction-int", R"({"formatVersion": 1, "id": "b", "floors": [{"id": "f", "background": {"path": "p", "page": 1.5}}]})"},
        {"negative-page", R"({"formatVersion": 1, "id": "b", "floors": [{"id": "f", "background": {"path": "p", "page": -1}}]})"},
        {"map-of-strings", R"({"formatVersion": 1, "id": "b", "accessPoints": [{"id": "a", "models": [{"model": "ld", "wallAttenuation": {"brick": "x"}}]}]})"},
        {"no-model-name", R"({"formatVersion": 1, "id": "b", "accessPoints": [{"id": "a", "models": [{"txPower": -40}]}]})"},
        {"not-object", R"([1, 2, 3])"},
    };
    std::vector<std::string> files;
    for (const auto& [name, text] : documents) {
        const LoadResult read = parseFloorplan(text);
        EXPECT_FALSE(read.building.has_value()) << name << " was accepted by the reader";
        files.push_back(writeDocument(name, text));
    }
    const SchemaRun run = validateWithSchema(files);
    ASSERT_EQ(run.exitCode, 0) << run.output;
    for (const std::string& file : files)
        EXPECT_EQ(verdictOf(run, file).rfind("invalid ", 0), 0u) << file << " passed the schema\n" << run.output;
}

TEST_F(FloorplanSchema, SamplesValidate) {
    const fs::path samples = fs::path(FLOOR_SOURCE_DIR) / "samples";
    std::vector<std::string> files;
    if (fs::exists(samples)) {
        for (const auto& entry : fs::recursive_directory_iterator(samples)) {
            const std::string name = entry.path().filename().string();
            if (entry.is_regular_file() && name.size() > 15 && name.ends_with(".floorplan.json"))
                files.push_back(entry.path().string());
        }
    }
    std::sort(files.begin(), files.end());
    if (files.empty()) GTEST_SKIP() << "no samples/**/*.floorplan.json in the source tree yet";
    const SchemaRun run = validateWithSchema(files);
    ASSERT_EQ(run.exitCode, 0) << run.output;
    for (const std::string& file : files) EXPECT_EQ(verdictOf(run, file), "valid " + file) << run.output;
}

}  // namespace
}  // namespace libfloor
