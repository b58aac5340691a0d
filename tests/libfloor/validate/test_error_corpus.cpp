// SPDX-License-Identifier: GPL-3.0-or-later
// Every file of tests/data/errors/ is named <code>--<what is broken>.floorplan.json; loading and
// validating it must refuse it with an error of that code, without crashing or hanging.

#include <libfloor/io/floorplan_json.hpp>
#include <libfloor/validate/validate.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <future>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace libfloor {
namespace {

namespace fs = std::filesystem;

const fs::path kCorpusDir = fs::path(FLOOR_SOURCE_DIR) / "tests" / "data" / "errors";
constexpr std::string_view kSuffix = ".floorplan.json";

// Validator error codes the reader already refuses as "schema" errors, so a file can never reach
// the validator with them; each has a schema--<code-ish> file instead (listed here).
const std::map<std::string, std::string> kPreemptedByReader{
    {"empty-id", "schema--empty-wall-id"},
    {"stair-without-quads", "schema--stair-without-quads"},
    {"non-finite-number", "schema--number-overflows-to-infinity"},
    {"beacon-id-out-of-range", "schema--beacon-major-above-65535"},
};

std::vector<std::string> corpusFiles() {
    std::vector<std::string> names;
    std::error_code error;
    for (const auto& entry : fs::directory_iterator(kCorpusDir, error)) {
        const std::string name = entry.path().filename().string();
        if (name.size() > kSuffix.size() && name.ends_with(kSuffix)) names.push_back(name);
    }
    std::sort(names.begin(), names.end());
    return names;
}

std::string codeOf(const std::string& fileName) { return fileName.substr(0, fileName.find("--")); }

struct Outcome {
    LoadResult load;
    std::vector<Diagnostic> validation;
};

Outcome loadAndValidate(const std::string& path) {
    Outcome outcome;
    outcome.load = loadFloorplan(path);
    if (outcome.load.building) outcome.validation = validateBuilding(*outcome.load.building);
    return outcome;
}

class ErrorCorpus : public ::testing::TestWithParam<std::string> {};

TEST_P(ErrorCorpus, IsRefusedWithTheCodeInItsName) {
    const std::string fileName = GetParam();
    const std::string code = codeOf(fileName);
    const std::string path = (kCorpusDir / fileName).string();

    auto pending = std::async(std::launch::async, loadAndValidate, path);
    if (pending.wait_for(std::chrono::seconds(20)) != std::future_status::ready) {
        // A hung loader cannot be stopped from here; end the run so the hang is seen at once.
        std::fprintf(stderr, "%s: loading or validating hangs\n", fileName.c_str());
        std::_Exit(EXIT_FAILURE);
    }
    const Outcome outcome = pending.get();

    std::vector<Diagnostic> all = outcome.load.diagnostics;
    all.insert(all.end(), outcome.validation.begin(), outcome.validation.end());
    std::string listing;
    for (const Diagnostic& d : all) listing += formatDiagnostic(d, fileName) + "\n";

    EXPECT_TRUE(hasErrors(all)) << fileName << " was accepted:\n" << listing;
    const auto match = std::find_if(all.begin(), all.end(), [&](const Diagnostic& d) {
        return d.code == code && d.severity == Severity::Error;
    });
    ASSERT_NE(match, all.end()) << "no error [" << code << "] for " << fileName << ":\n" << listing;
    EXPECT_FALSE(match->message.empty());

    const auto rules = validationRules();
    const auto rule = std::find_if(rules.begin(), rules.end(), [&](const ValidationRule& r) { return r.code == code; });
    if (rule != rules.end()) {
        EXPECT_FALSE(match->pointer.empty()) << listing;
        EXPECT_FALSE(match->hint.empty()) << listing;
        if (rule->namesElement) EXPECT_FALSE(match->elementId.empty()) << "[" << code << "] names no element:\n" << listing;
    } else if (code == "json-syntax") {
        EXPECT_GT(match->line, 0) << "a syntax error should say where:\n" << listing;
    } else if (code == "schema") {
        EXPECT_FALSE(match->pointer.empty()) << "a schema error should say where:\n" << listing;
    } else {
        EXPECT_EQ(code, "unsupported-version") << "unknown code in file name " << fileName;
    }
}

INSTANTIATE_TEST_SUITE_P(Files, ErrorCorpus, ::testing::ValuesIn(corpusFiles()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                             std::string name = info.param.substr(0, info.param.size() - kSuffix.size());
                             for (char& c : name) {
                                 if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9'))) c = '_';
                             }
                             return name;
                         });
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(ErrorCorpus);

TEST(ErrorCorpusCoverage, EveryErrorCodeHasABrokenFile) {
    const std::vector<std::string> files = corpusFiles();
    ASSERT_FALSE(files.empty()) << "no files in " << kCorpusDir;
    std::map<std::string, int> perCode;
    std::set<std::string> stems;
    for (const std::string& file : files) {
        ++perCode[codeOf(file)];
        stems.insert(file.substr(0, file.size() - kSuffix.size()));
    }
    for (const ValidationRule& rule : validationRules()) {
        if (rule.severity != Severity::Error) continue;
        const std::string code(rule.code);
        if (const auto preempted = kPreemptedByReader.find(code); preempted != kPreemptedByReader.end()) {
            EXPECT_TRUE(stems.count(preempted->second)) << code << " should be covered by " << preempted->second;
            continue;
        }
        EXPECT_GE(perCode[code], 1) << "no tests/data/errors/" << code << "--*.floorplan.json";
    }
    EXPECT_GE(perCode["json-syntax"], 3);
    EXPECT_GE(perCode["schema"], 3);
    EXPECT_GE(perCode["unsupported-version"], 1);
}

}  // namespace
}  // namespace libfloor
