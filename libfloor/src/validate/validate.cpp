// SPDX-License-Identifier: GPL-3.0-or-later
#include <libfloor/validate/validate.hpp>

#include "checks.hpp"
#include "file_order.hpp"

namespace libfloor {

std::vector<Diagnostic> validateBuilding(const Building& building, const ValidationOptions& options) {
    validation::DiagnosticSink sink;
    validation::ValidationContext context(building, options, sink);
    validation::checkGeoreference(context);
    validation::checkIds(context);
    validation::checkFloors(context);
    validation::checkWalls(context);
    validation::checkStairs(context);
    validation::checkElevators(context);
    validation::checkRadio(context);
    validation::checkMeasurements(context);
    std::vector<Diagnostic> diagnostics = sink.takeDiagnostics();
    validation::sortInFileOrder(diagnostics);
    return diagnostics;
}

}  // namespace libfloor
