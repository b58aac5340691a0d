// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Numbers as text for SVG pictures, JSON figures and text reports. libfloor uses the runtime's
// formatter (libfloor_rt/number_format.hpp, Apache-2.0, which GPL code may use; the runtime may
// not use libfloor): fixed-point with a chosen number of decimals, the same bytes in every locale.
//
//   formatNumber(2.5, 2)                       "2.50"
//   formatNumber(2.5, 2, TrailingZeros::Trim)  "2.5"
//   formatNumber(-0.001, 2)                    "0.00"  (never "-0", "-0.00")
//   formatNumber(NaN or ±inf, 1)               "0.0"   (a picture or report needs a number)
//   formatExact(0.1)                           "0.1"   (the value as given, shortest form)

#include <libfloor_rt/number_format.hpp>

#include <string>

namespace libfloor {

using rt::formatNumber;
using rt::TrailingZeros;

// A value as given, for reports and messages that echo the input: the shortest text that reads
// back as the same double ("0.1", "1234.5", "1e+300"), "0" for both zeros, and "nan", "inf",
// "-inf" for what is not finite (a message about a bad value shows it).
std::string formatExact(double value);

}  // namespace libfloor
