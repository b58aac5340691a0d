// SPDX-License-Identifier: GPL-3.0-or-later
#include "application.hpp"

#include <iostream>

int main(int argc, char** argv) {
    libfloor::cli::Streams streams{std::cout, std::cerr};
    const int code = libfloor::cli::runMapcompiler(argc, argv, streams);
    std::cout.flush();
    return code;
}
