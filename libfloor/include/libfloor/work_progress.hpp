// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// How a long computation (the walkable surface, a navigation model, a Wi-Fi fit) tells how far
// it is and learns that it should stop. A default WorkProgress reports nowhere and never stops,
// so a computation given none behaves exactly as without it.
//
// At its natural loop boundaries a computation calls checkpoint(fraction): the fraction done
// (0 to 1) is reported, then a requested stop throws WorkCancelled, which unwinds the
// computation without a result. Reporting first lets a report's receiver request the stop and
// have it take effect at once. Worker threads of a parallel loop call throwIfStopped() instead
// (TBB cancels the other workers of the loop and rethrows in the calling thread).

#include <algorithm>
#include <exception>
#include <functional>
#include <memory>
#include <stop_token>
#include <utility>

namespace libfloor {

struct WorkCancelled : std::exception {
    const char* what() const noexcept override { return "the work was cancelled on request"; }
};

class WorkProgress {
public:
    using Report = std::function<void(double fraction)>;

    WorkProgress() = default;
    WorkProgress(Report report, std::stop_token stop)
        : m_report(report ? std::make_shared<const Report>(std::move(report)) : nullptr), m_stop(std::move(stop)) {}

    // Reports `fraction` of this work done, then throws WorkCancelled when a stop was requested.
    void checkpoint(double fraction) const {
        if (m_report) (*m_report)(m_from + m_span * std::clamp(fraction, 0.0, 1.0));
        throwIfStopped();
    }
    void throwIfStopped() const {
        if (m_stop.stop_requested()) throw WorkCancelled{};
    }
    bool stopRequested() const { return m_stop.stop_requested(); }

    // The share [from, to] of this work: the part's fractions 0..1 are reported as from..to.
    WorkProgress part(double from, double to) const {
        WorkProgress sub = *this;
        sub.m_from = m_from + m_span * from;
        sub.m_span = m_span * (to - from);
        return sub;
    }

private:
    std::shared_ptr<const Report> m_report;
    std::stop_token m_stop;
    double m_from = 0.0;
    double m_span = 1.0;
};

}  // namespace libfloor
