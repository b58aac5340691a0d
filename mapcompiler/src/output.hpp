// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Printing shared by the commands: diagnostics for people and for machines, numbers in one
// fixed form, and the exit code a list of diagnostics calls for.

#include "exit_code.hpp"

#include <libfloor/diagnostics.hpp>

#include <nlohmann/json_fwd.hpp>

#include <ostream>
#include <string>
#include <vector>

namespace libfloor::cli {

// The shortest text that reads back to the same double ("3", "0.1", "-2.5e-07"), so that
// human output is stable and free of printf rounding noise: libfloor::formatExact.
std::string formatNumber(double value);

nlohmann::ordered_json diagnosticToJson(const Diagnostic& diagnostic);

// One line per diagnostic (libfloor::formatDiagnostic), `fileName` first.
void printDiagnostics(std::ostream& stream, const std::vector<Diagnostic>& diagnostics, const std::string& fileName);

// Whether an error of `code` is among them.
bool hasErrorWithCode(const std::vector<Diagnostic>& diagnostics, const std::string& code);

int countSeverity(const std::vector<Diagnostic>& diagnostics, Severity severity);

// "1 error, 2 warnings"
std::string describeCounts(int errors, int warnings);

// Ok when there is no error; otherwise the most specific code: an unsupported version (4) before
// an unreadable file (3) before anything else wrong with the input (1).
ExitCode exitCodeFor(const std::vector<Diagnostic>& diagnostics);

// Two-space indented, keys in insertion order, final newline.
void printJson(std::ostream& stream, const nlohmann::ordered_json& document);

}  // namespace libfloor::cli
