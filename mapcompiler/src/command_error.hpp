// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "exit_code.hpp"

#include <stdexcept>
#include <string>

namespace libfloor::cli {

// Thrown by Command::setup() when the arguments make no sense together; exit code 2.
class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Thrown by Command::run() to stop with an exit code. The message goes to stderr; it is empty
// when the command already printed the diagnostics that explain the failure.
class CommandFailure : public std::runtime_error {
public:
    CommandFailure(ExitCode code, const std::string& message) : std::runtime_error(message), m_code(code) {}
    ExitCode code() const { return m_code; }

private:
    ExitCode m_code;
};

}  // namespace libfloor::cli
