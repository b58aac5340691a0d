// SPDX-License-Identifier: GPL-3.0-or-later
#include "bounded_least_squares.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace libfloor::detail {

Eigen::VectorXd solveBoundedLeastSquares(const Eigen::MatrixXd& h, const Eigen::VectorXd& g,
                                         const Eigen::VectorXd& lo, const Eigen::VectorXd& hi,
                                         const Eigen::VectorXd& start) {
    const Eigen::Index n = g.size();
    enum class State { Free, AtLower, AtUpper };
    std::vector<State> state(static_cast<std::size_t>(n), State::Free);
    Eigen::VectorXd x = start.cwiseMax(lo).cwiseMin(hi);
    auto stateOf = [&](Eigen::Index i) -> State& { return state[static_cast<std::size_t>(i)]; };

    // Each pass either accepts an interior solution or fixes one more variable at a bound, and a
    // variable is only released when that strictly lowers the objective, so it terminates; the
    // bound on passes is a guard against rounding.
    for (int pass = 0; pass < 20 * static_cast<int>(n) + 20; ++pass) {
        std::vector<Eigen::Index> freeIndex;
        for (Eigen::Index i = 0; i < n; ++i) {
            if (stateOf(i) == State::Free) freeIndex.push_back(i);
        }
        const auto m = static_cast<Eigen::Index>(freeIndex.size());
        if (m > 0) {
            Eigen::MatrixXd hf(m, m);
            Eigen::VectorXd rhs(m);
            for (Eigen::Index a = 0; a < m; ++a) {
                rhs(a) = g(freeIndex[static_cast<std::size_t>(a)]);
                for (Eigen::Index j = 0; j < n; ++j) {
                    if (stateOf(j) != State::Free) rhs(a) -= h(freeIndex[static_cast<std::size_t>(a)], j) * x(j);
                }
                for (Eigen::Index b = 0; b < m; ++b) {
                    hf(a, b) = h(freeIndex[static_cast<std::size_t>(a)], freeIndex[static_cast<std::size_t>(b)]);
                }
            }
            const Eigen::VectorXd target = hf.ldlt().solve(rhs);
            // Walk from x towards the free optimum until the first bound blocks.
            double alpha = 1.0;
            Eigen::Index blocking = -1;
            bool blockingAtLower = false;
            for (Eigen::Index a = 0; a < m; ++a) {
                const Eigen::Index i = freeIndex[static_cast<std::size_t>(a)];
                const double step = target(a) - x(i);
                if (target(a) < lo(i) && step < 0) {
                    const double t = (lo(i) - x(i)) / step;
                    if (t < alpha) { alpha = t; blocking = i; blockingAtLower = true; }
                } else if (target(a) > hi(i) && step > 0) {
                    const double t = (hi(i) - x(i)) / step;
                    if (t < alpha) { alpha = t; blocking = i; blockingAtLower = false; }
                }
            }
            alpha = std::clamp(alpha, 0.0, 1.0);
            for (Eigen::Index a = 0; a < m; ++a) {
                const Eigen::Index i = freeIndex[static_cast<std::size_t>(a)];
                x(i) = std::clamp(x(i) + alpha * (target(a) - x(i)), lo(i), hi(i));
            }
            if (blocking >= 0) {
                x(blocking) = blockingAtLower ? lo(blocking) : hi(blocking);
                stateOf(blocking) = blockingAtLower ? State::AtLower : State::AtUpper;
                continue;
            }
        }
        // Interior optimum of the free variables: release the bound variable that most wants to
        // move inwards (gradient of the objective is 2(Hx − g)).
        const Eigen::VectorXd gradient = h * x - g;
        Eigen::Index release = -1;
        double strongest = 1e-10 * (1.0 + g.cwiseAbs().maxCoeff());
        for (Eigen::Index i = 0; i < n; ++i) {
            const double pull = stateOf(i) == State::AtLower ? -gradient(i)
                                : stateOf(i) == State::AtUpper ? gradient(i) : 0.0;
            if (pull > strongest) { strongest = pull; release = i; }
        }
        if (release < 0) break;
        stateOf(release) = State::Free;
    }
    return x;
}

}  // namespace libfloor::detail
