// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Collects the diagnostics of one validation run; the severity comes from the rule table, so a
// code is reported at the same severity everywhere.

#include <libfloor/diagnostics.hpp>

#include <string>
#include <string_view>
#include <vector>

namespace libfloor::validation {

class DiagnosticSink {
public:
    void report(std::string_view code, const std::string& elementId, const std::string& pointer,
                std::string message, std::string hint);
    std::vector<Diagnostic> takeDiagnostics();

private:
    std::vector<Diagnostic> m_diagnostics;
};

// Numbers for messages: at most three decimals, no trailing zeros, "NaN"/"inf" spelled out;
// locale-independent so messages are byte-identical everywhere.
std::string formatNumber(double value);
std::string formatMetres(double value);  // "2.35 m"

// "wall 'w3'", or "wall without id" when the id is empty.
std::string describe(std::string_view kind, const std::string& id);

// RFC 6901 escaping of one reference token ('~' → "~0", '/' → "~1").
std::string pointerToken(std::string_view key);

}  // namespace libfloor::validation
