// SPDX-License-Identifier: GPL-3.0-or-later
#include "output.hpp"

#include <libfloor/io/number_format.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>

namespace libfloor::cli {

namespace {

// The codes libfloor::io gives the two failures that have exit codes of their own.
constexpr const char* kUnsupportedVersionCode = "unsupported-version";
constexpr const char* kIoCode = "io";

std::string plural(int count, const char* singular, const char* pluralForm) {
    return std::to_string(count) + ' ' + (count == 1 ? singular : pluralForm);
}

}  // namespace

bool hasErrorWithCode(const std::vector<Diagnostic>& diagnostics, const std::string& code) {
    return std::any_of(diagnostics.begin(), diagnostics.end(), [&](const Diagnostic& d) {
        return d.severity == Severity::Error && d.code == code;
    });
}

std::string formatNumber(double value) { return libfloor::formatExact(value); }

nlohmann::ordered_json diagnosticToJson(const Diagnostic& diagnostic) {
    nlohmann::ordered_json json;
    json["severity"] = toString(diagnostic.severity);
    json["code"] = diagnostic.code;
    json["elementId"] = diagnostic.elementId;
    json["pointer"] = diagnostic.pointer;
    json["line"] = diagnostic.line;
    json["column"] = diagnostic.column;
    json["message"] = diagnostic.message;
    json["hint"] = diagnostic.hint;
    return json;
}

void printDiagnostics(std::ostream& stream, const std::vector<Diagnostic>& diagnostics, const std::string& fileName) {
    for (const Diagnostic& diagnostic : diagnostics) stream << formatDiagnostic(diagnostic, fileName) << '\n';
}

int countSeverity(const std::vector<Diagnostic>& diagnostics, Severity severity) {
    return static_cast<int>(std::count_if(diagnostics.begin(), diagnostics.end(),
                                          [&](const Diagnostic& d) { return d.severity == severity; }));
}

std::string describeCounts(int errors, int warnings) {
    return plural(errors, "error", "errors") + ", " + plural(warnings, "warning", "warnings");
}

ExitCode exitCodeFor(const std::vector<Diagnostic>& diagnostics) {
    if (!hasErrors(diagnostics)) return ExitCode::Ok;
    if (hasErrorWithCode(diagnostics, kUnsupportedVersionCode)) return ExitCode::UnsupportedVersion;
    if (hasErrorWithCode(diagnostics, kIoCode)) return ExitCode::IoError;
    return ExitCode::InvalidInput;
}

void printJson(std::ostream& stream, const nlohmann::ordered_json& document) {
    // Replace invalid UTF-8 rather than throw: a report must come out whatever the input held.
    stream << document.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) << '\n';
}

}  // namespace libfloor::cli
