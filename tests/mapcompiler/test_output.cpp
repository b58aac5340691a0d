// SPDX-License-Identifier: GPL-3.0-or-later
#include "output.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <limits>
#include <sstream>

using namespace libfloor;
using namespace libfloor::cli;

namespace {

Diagnostic error(const std::string& code) {
    Diagnostic diagnostic;
    diagnostic.code = code;
    return diagnostic;
}

Diagnostic warning(const std::string& code) {
    Diagnostic diagnostic = error(code);
    diagnostic.severity = Severity::Warning;
    return diagnostic;
}

}  // namespace

TEST(FormatNumber, UsesTheShortestRoundTripForm) {
    EXPECT_EQ(formatNumber(3.0), "3");
    EXPECT_EQ(formatNumber(0.1), "0.1");
    EXPECT_EQ(formatNumber(-2.5), "-2.5");
    EXPECT_EQ(formatNumber(1.0 / 3.0), "0.3333333333333333");
    EXPECT_EQ(formatNumber(-0.0), "0");
    EXPECT_EQ(formatNumber(std::numeric_limits<double>::infinity()), "inf");
    EXPECT_EQ(formatNumber(std::numeric_limits<double>::quiet_NaN()), "nan");
}

TEST(ExitCodeFor, PicksTheMostSpecificCode) {
    EXPECT_EQ(exitCodeFor({}), ExitCode::Ok);
    EXPECT_EQ(exitCodeFor({warning("io"), warning("schema")}), ExitCode::Ok);
    EXPECT_EQ(exitCodeFor({error("schema")}), ExitCode::InvalidInput);
    EXPECT_EQ(exitCodeFor({error("schema"), error("io")}), ExitCode::IoError);
    EXPECT_EQ(exitCodeFor({error("io"), error("unsupported-version")}), ExitCode::UnsupportedVersion);
}

TEST(DescribeCounts, UsesSingularForOne) {
    EXPECT_EQ(describeCounts(0, 0), "0 errors, 0 warnings");
    EXPECT_EQ(describeCounts(1, 1), "1 error, 1 warning");
    EXPECT_EQ(describeCounts(2, 3), "2 errors, 3 warnings");
}

TEST(DiagnosticToJson, KeepsTheDocumentedKeyOrder) {
    Diagnostic diagnostic;
    diagnostic.severity = Severity::Warning;
    diagnostic.code = "door-outside-wall";
    diagnostic.elementId = "d1";
    diagnostic.pointer = "/floors/0/walls/2/doors/0";
    diagnostic.line = 12;
    diagnostic.column = 7;
    diagnostic.message = "The door does not fit.";
    diagnostic.hint = "Shorten it.";
    std::ostringstream stream;
    printJson(stream, diagnosticToJson(diagnostic));
    EXPECT_EQ(stream.str(),
              "{\n"
              "  \"severity\": \"warning\",\n"
              "  \"code\": \"door-outside-wall\",\n"
              "  \"elementId\": \"d1\",\n"
              "  \"pointer\": \"/floors/0/walls/2/doors/0\",\n"
              "  \"line\": 12,\n"
              "  \"column\": 7,\n"
              "  \"message\": \"The door does not fit.\",\n"
              "  \"hint\": \"Shorten it.\"\n"
              "}\n");
}

TEST(PrintJson, ReplacesInvalidUtf8InsteadOfThrowing) {
    std::ostringstream stream;
    EXPECT_NO_THROW(printJson(stream, nlohmann::ordered_json(std::string("bad \xff byte"))));
    EXPECT_NE(stream.str().find("bad"), std::string::npos);
}

TEST(PrintDiagnostics, WritesOneLinePerDiagnostic) {
    std::ostringstream stream;
    printDiagnostics(stream, {error("schema"), warning("unused")}, "a.floorplan.json");
    EXPECT_EQ(stream.str(),
              "a.floorplan.json: error [schema]: \n"
              "a.floorplan.json: warning [unused]: \n");
}
