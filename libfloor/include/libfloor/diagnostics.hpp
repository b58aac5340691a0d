// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// What loading, validating and building report to a building operator.

#include <string>
#include <vector>

namespace libfloor {

enum class Severity { Error, Warning, Info };

struct Diagnostic {
    Severity severity = Severity::Error;
    std::string code;         // stable, kebab-case: "door-outside-wall", "json-syntax", ...
    std::string elementId;    // the element at fault; empty when none applies (e.g. bad JSON)
    std::string pointer;      // JSON pointer into the source file (RFC 6901); "" is the document
    int line = 0;             // 1-based line in the source file, 0 when not known
    int column = 0;           // 1-based column, 0 when not known
    std::string message;      // what is wrong, in a sentence
    std::string hint;         // how to fix it, in a sentence; may be empty
    friend bool operator==(const Diagnostic&, const Diagnostic&) = default;
};

const char* toString(Severity severity);

// A diagnostic without a line and column (readers that know them fill them in).
Diagnostic makeDiagnostic(Severity severity, std::string code, std::string elementId, std::string pointer,
                          std::string message, std::string hint = {});

bool hasErrors(const std::vector<Diagnostic>& diagnostics);

// One line for a terminal: "file:line:col: error [code] element 'w3' at /floors/0/walls/3: message (hint)".
std::string formatDiagnostic(const Diagnostic& diagnostic, const std::string& fileName);

}  // namespace libfloor
