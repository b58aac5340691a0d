// SPDX-License-Identifier: GPL-3.0-or-later
#include <libfloor/diagnostics.hpp>

#include <algorithm>
#include <utility>

namespace libfloor {

const char* toString(Severity severity) {
    switch (severity) {
    case Severity::Error: return "error";
    case Severity::Warning: return "warning";
    case Severity::Info: return "info";
    }
    return "error";
}

Diagnostic makeDiagnostic(Severity severity, std::string code, std::string elementId, std::string pointer,
                          std::string message, std::string hint) {
    Diagnostic d;
    d.severity = severity;
    d.code = std::move(code);
    d.elementId = std::move(elementId);
    d.pointer = std::move(pointer);
    d.message = std::move(message);
    d.hint = std::move(hint);
    return d;
}

bool hasErrors(const std::vector<Diagnostic>& diagnostics) {
    return std::any_of(diagnostics.begin(), diagnostics.end(),
                       [](const Diagnostic& d) { return d.severity == Severity::Error; });
}

std::string formatDiagnostic(const Diagnostic& d, const std::string& fileName) {
    std::string out = fileName;
    if (d.line > 0) {
        out += ':' + std::to_string(d.line);
        if (d.column > 0) out += ':' + std::to_string(d.column);
    }
    out += ": ";
    out += toString(d.severity);
    out += " [" + d.code + "]";
    if (!d.elementId.empty()) out += " element '" + d.elementId + "'";
    if (!d.pointer.empty()) out += " at " + d.pointer;
    out += ": " + d.message;
    if (!d.hint.empty()) out += " (" + d.hint + ")";
    return out;
}

}  // namespace libfloor
