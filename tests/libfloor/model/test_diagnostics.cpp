// SPDX-License-Identifier: GPL-3.0-or-later
#include <libfloor/diagnostics.hpp>

#include <gtest/gtest.h>

namespace libfloor {
namespace {

TEST(Diagnostics, FormatNamesFileLineElementPointerAndHint) {
    Diagnostic d;
    d.severity = Severity::Error;
    d.code = "door-outside-wall";
    d.elementId = "door-2";
    d.pointer = "/floors/0/walls/3/doors/0";
    d.message = "door 'door-2' ends 0.40 m past the end of wall 'wall-4' (length 3.00 m)";
    d.hint = "reduce its offset or width";
    EXPECT_EQ(formatDiagnostic(d, "office.floorplan.json"),
              "office.floorplan.json: error [door-outside-wall] element 'door-2' at /floors/0/walls/3/doors/0: "
              "door 'door-2' ends 0.40 m past the end of wall 'wall-4' (length 3.00 m) (reduce its offset or width)");
    Diagnostic syntax{.severity = Severity::Error, .code = "json-syntax", .line = 3, .column = 7, .message = "unexpected '}'"};
    EXPECT_EQ(formatDiagnostic(syntax, "x.json"), "x.json:3:7: error [json-syntax]: unexpected '}'");
}

TEST(Diagnostics, HasErrorsIgnoresWarnings) {
    EXPECT_FALSE(hasErrors({}));
    EXPECT_FALSE(hasErrors({Diagnostic{.severity = Severity::Warning}}));
    EXPECT_TRUE(hasErrors({Diagnostic{.severity = Severity::Warning}, Diagnostic{.severity = Severity::Error}}));
}

}  // namespace
}  // namespace libfloor
