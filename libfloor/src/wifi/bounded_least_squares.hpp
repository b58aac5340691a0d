// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Box-constrained linear least squares in normal-equation form: minimise x'Hx − 2g'x subject to
// lo ≤ x ≤ hi, with H symmetric positive definite (the caller adds a small ridge). A primal
// active-set method: exact for these small problems (≤ 12 unknowns) and deterministic.

#include <Eigen/Dense>

namespace libfloor::detail {

Eigen::VectorXd solveBoundedLeastSquares(const Eigen::MatrixXd& h, const Eigen::VectorXd& g,
                                         const Eigen::VectorXd& lo, const Eigen::VectorXd& hi,
                                         const Eigen::VectorXd& start);

}  // namespace libfloor::detail
