// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/simulation/trajectory.hpp>

#include <libfloor_rt/portable_math.hpp>
#include <libfloor_rt/sensors/angles.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace libfloor::rt {

namespace {

SimPoint lerp(const SimPoint& a, const SimPoint& b, double f) {
    return {a.x + (b.x - a.x) * f, a.y + (b.y - a.y) * f, a.z + (b.z - a.z) * f, b.floor};
}

}  // namespace

std::size_t Trajectory::Run::segmentAt(double s) const {
    const auto it = std::upper_bound(distance.begin(), distance.end(), s);
    const std::size_t i = it == distance.begin() ? 0 : static_cast<std::size_t>(it - distance.begin()) - 1;
    return std::min(i, points.size() - 2);
}

SimPoint Trajectory::Run::pointAt(double s) const {
    const std::size_t i = segmentAt(s);
    const double length = distance[i + 1] - distance[i];
    const double f = length > 0.0 ? std::clamp((s - distance[i]) / length, 0.0, 1.0) : 1.0;
    return lerp(points[i], points[i + 1], f);
}

double Trajectory::Run::headingAt(double s) const {
    const std::size_t i = segmentAt(s);
    double h = heading[i];
    // Blend into the next segment's heading before its corner, out of the previous one after
    // the corner at the segment's start; blend windows never overlap (radius ≤ half a segment).
    const double rEnd = radius[i + 1];
    if (rEnd > 0.0 && s > distance[i + 1] - rEnd && i + 1 < heading.size()) {
        h += (heading[i + 1] - heading[i]) * (s - (distance[i + 1] - rEnd)) / (2.0 * rEnd);
    }
    const double rStart = radius[i];
    if (rStart > 0.0 && s < distance[i] + rStart && i > 0) {
        h -= (heading[i] - heading[i - 1]) * ((distance[i] + rStart) - s) / (2.0 * rStart);
    }
    return h;
}

TrajectoryState Trajectory::at(double tS) const {
    TrajectoryState state;
    if (m_spans.empty()) return state;
    const auto it = std::upper_bound(m_spans.begin(), m_spans.end(), tS, [](double t, const Span& s) { return t < s.t0; });
    const Span& span = it == m_spans.begin() ? m_spans.front() : *(it - 1);
    const double length = span.t1 - span.t0;
    const double f = length > 0.0 ? std::clamp((tS - span.t0) / length, 0.0, 1.0) : 1.0;
    switch (span.kind) {
        case SpanKind::Stand:
            state.position = span.from;
            state.headingRad = span.heading0;
            break;
        case SpanKind::Turn:
            state.position = span.from;
            state.headingRad = span.heading0 + (span.heading1 - span.heading0) * f;
            state.motion = SimMotion::Turning;
            break;
        case SpanKind::Step: {
            const Run& run = m_runs[span.run];
            const double s = span.s0 + (span.s1 - span.s0) * f;
            state.position = run.pointAt(s);
            state.headingRad = run.headingAt(s);
            state.motion = span.stairs ? SimMotion::Stairs : SimMotion::Walking;
            state.speedMps = length > 0.0 ? (span.s1 - span.s0) / length : 0.0;
            state.gaitPhase = std::min(f, 0.999999);
            state.gaitFrequencyHz = length > 0.0 ? 1.0 / length : 0.0;
            state.gaitAmplitude = span.amplitude;
            break;
        }
        case SpanKind::Ride: {
            // Jerk-limited: the acceleration rises and falls as sin² over rideAccelS, so that
            // the ride's start and stop stay below the step detector's band (> 1 Hz).
            const double t = std::clamp(tS - span.t0, 0.0, length);
            const double ta = span.rideAccelS;
            const double tc = span.rideCruiseS;
            const double a = span.rideAccel;
            const double v = 0.5 * a * ta;  // cruise speed
            const double w = std::numbers::pi / ta;
            // Distance covered after time u of a sin² acceleration phase.
            const auto rampDistance = [&](double u) { return 0.5 * a * (0.5 * u * u - (1.0 - portable::cos(2.0 * w * u)) / (4.0 * w * w)); };
            double travelled = 0.0;
            if (t < ta) {
                travelled = rampDistance(t);
                state.verticalAccelMps2 = a * portable::sin(w * t) * portable::sin(w * t);
            } else if (t < ta + tc) {
                travelled = rampDistance(ta) + v * (t - ta);
            } else {
                const double td = std::min(t - ta - tc, ta);
                travelled = rampDistance(ta) + v * tc + v * td - rampDistance(td);
                state.verticalAccelMps2 = -a * portable::sin(w * td) * portable::sin(w * td);
            }
            const double total = std::abs(span.to.z - span.from.z);
            const double dir = span.to.z >= span.from.z ? 1.0 : -1.0;
            state.position = span.from;
            state.position.z = span.from.z + dir * std::min(travelled, total);
            state.position.floor = f < 0.5 ? span.from.floor : span.to.floor;
            state.verticalAccelMps2 *= dir;
            state.headingRad = span.heading0;
            state.motion = SimMotion::Elevator;
            break;
        }
    }
    if (state.gaitPhase < 0.0 && !m_jolts.empty()) {
        const auto j = std::upper_bound(m_jolts.begin(), m_jolts.end(), tS, [](double t, const Jolt& x) { return t < x.t0; });
        if (j != m_jolts.begin()) {
            const Jolt& jolt = *(j - 1);
            if (tS < jolt.t0 + jolt.durationS) {
                state.gaitPhase = (tS - jolt.t0) / jolt.durationS;
                state.gaitFrequencyHz = 1.0 / jolt.durationS;
                state.gaitAmplitude = jolt.amplitude;
            }
        }
    }
    return state;
}

Trajectory buildTrajectory(const WalkPlan& plan, const WalkerOptions& options, SimRandom& random) {
    using Span = Trajectory::Span;
    using SpanKind = Trajectory::SpanKind;
    Trajectory out;
    double t = 0.0;
    SimPoint at = plan.start;
    double heading = plan.startHeadingRad;

    const auto stand = [&](double seconds) {
        if (!(seconds > 0.0)) return;
        Span s;
        s.kind = SpanKind::Stand;
        s.t0 = t;
        s.t1 = t + seconds;
        s.from = at;
        s.heading0 = s.heading1 = heading;
        out.m_spans.push_back(s);
        // Jolts: a Poisson process at joltsPerMinute, each fully inside the stand.
        const double rate = options.joltsPerMinute / 60.0;
        if (rate > 0.0) {
            double next = t - portable::log(1.0 - random.uniform()) / rate;
            while (next + 0.6 < s.t1) {
                out.m_jolts.push_back({next, 0.5, random.uniform(1.5, 2.5)});
                next += 0.6 - portable::log(1.0 - random.uniform()) / rate;
            }
        }
        t = s.t1;
    };
    const auto turnTo = [&](double target, double rate) {
        if (std::abs(target - heading) < 1e-9 || !(rate > 0.0)) {
            heading = target;
            return;
        }
        Span s;
        s.kind = SpanKind::Turn;
        s.t0 = t;
        s.t1 = t + std::abs(target - heading) / rate;
        s.from = at;
        s.heading0 = heading;
        s.heading1 = target;
        out.m_spans.push_back(s);
        t = s.t1;
        heading = target;
    };

    std::vector<const PlanItem*> pending;  // consecutive walk items
    const auto flushRun = [&]() {
        if (pending.empty()) return;
        Trajectory::Run run;
        run.points.push_back(at);
        for (const PlanItem* item : pending) {
            const SimPoint& last = run.points.back();
            if (portable::hypot(item->to.x - last.x, item->to.y - last.y) < 1e-6) {
                run.points.back().z = item->to.z;  // a purely vertical piece: keep the height
                run.points.back().floor = item->to.floor;
                continue;
            }
            run.points.push_back(item->to);
            run.ground.push_back(item->ground);
        }
        pending.clear();
        if (run.points.size() < 2) {
            at = run.points.back();
            return;
        }
        run.distance.push_back(0.0);
        for (std::size_t i = 1; i < run.points.size(); ++i) {
            run.distance.push_back(run.distance.back() +
                                   portable::hypot(run.points[i].x - run.points[i - 1].x, run.points[i].y - run.points[i - 1].y));
        }
        double h = 0.0;
        for (std::size_t i = 0; i + 1 < run.points.size(); ++i) {
            const double direction = portable::atan2(run.points[i + 1].y - run.points[i].y, run.points[i + 1].x - run.points[i].x);
            h = i == 0 ? heading + angleDifference(heading, direction) : h + angleDifference(h, direction);
            run.heading.push_back(h);
        }
        run.radius.assign(run.points.size(), 0.0);
        for (std::size_t i = 1; i + 1 < run.points.size(); ++i) {
            const double before = run.distance[i] - run.distance[i - 1];
            const double after = run.distance[i + 1] - run.distance[i];
            run.radius[i] = std::min({options.cornerRadiusM, 0.5 * before, 0.5 * after});
        }
        turnTo(run.heading.front(), options.turnOnSpotRateRadS);

        const std::size_t runIndex = out.m_runs.size();
        const double total = run.distance.back();
        double s = 0.0;
        while (s < total - 1e-9) {
            const std::size_t seg = run.segmentAt(s + 1e-6);
            const bool stairs = run.ground[seg] == SimGround::Stairs;
            const bool up = run.points[seg + 1].z >= run.points[seg].z;
            const double jitterL = 1.0 + options.stepJitter * random.normal();
            const double jitterT = 1.0 + options.stepJitter * random.normal();
            // Floors on lengths and rates: nonsense options must not stall the walk.
            const double nominal = std::max(stairs ? options.stairTreadM : options.stepLengthM * std::clamp(jitterL, 0.8, 1.2), 0.05);
            const double rate = std::max(stairs ? (up ? options.stairUpTreadsPerS : options.stairDownTreadsPerS) : options.cadenceHz, 0.2);
            // Steps never straddle a change of ground: a flight starts with its first tread.
            std::size_t last = seg;
            while (last + 1 < run.ground.size() && run.ground[last + 1] == run.ground[seg]) ++last;
            const double regionEnd = run.distance[last + 1];
            double s1 = s + nominal;
            if (regionEnd - s1 < 0.3 * nominal) s1 = regionEnd;  // a short remainder joins the last step
            const double fraction = std::max((s1 - s) / nominal, 0.5);
            Span step;
            step.kind = SpanKind::Step;
            step.t0 = t;
            step.t1 = t + fraction / rate * std::clamp(jitterT, 0.8, 1.2);
            step.run = runIndex;
            step.s0 = s;
            step.s1 = s1;
            step.stairs = stairs;
            step.amplitude = stairs ? (up ? random.uniform(1.3, 2.6) : random.uniform(2.0, 3.5)) : random.uniform(1.5, 3.0);
            // Starting and stopping are gentler than walking on.
            if (s == 0.0 || s1 >= total) step.amplitude *= 0.6;
            const bool soft = random.chance(options.softStepProbability);
            if (soft) step.amplitude *= 0.08;
            out.m_spans.push_back(step);
            out.m_steps.push_back({step.t0, step.t1 - step.t0, s1 - s, stairs, soft});
            t = step.t1;
            s = s1;
        }
        out.m_walked += total;
        at = run.points.back();
        heading = run.heading.back();
        out.m_runs.push_back(std::move(run));
    };

    stand(options.standAtStartS);
    for (const PlanItem& item : plan.items) {
        if (item.kind == PlanItemKind::Walk) {
            pending.push_back(&item);
            continue;
        }
        flushRun();
        switch (item.kind) {
            case PlanItemKind::Dwell:
                stand(item.durationS);
                break;
            case PlanItemKind::Turn:
                turnTo(heading + item.turnRad, std::abs(item.turnRateRadS));
                break;
            case PlanItemKind::Elevator: {
                const double distance = std::abs(item.to.z - at.z);
                if (!(distance > 1e-6) || !(options.elevatorAccelMps2 > 0.0) || !(options.elevatorSpeedMps > 0.0)) {
                    at.floor = item.to.floor;  // no height to ride
                    break;
                }
                stand(random.uniform(options.elevatorWaitMinS, options.elevatorWaitMaxS));
                const double a = options.elevatorAccelMps2;
                const double v = options.elevatorSpeedMps;
                Span ride;
                ride.kind = SpanKind::Ride;
                ride.rideAccel = a;
                // sin² acceleration phases of length T reach v = a·T/2 over a·T²/4 each.
                if (distance < 2.0 * v * v / a) {
                    ride.rideAccelS = std::sqrt(2.0 * distance / a);
                    ride.rideCruiseS = 0.0;
                } else {
                    ride.rideAccelS = 2.0 * v / a;
                    ride.rideCruiseS = (distance - 2.0 * v * v / a) / v;
                }
                ride.t0 = t;
                ride.t1 = t + 2.0 * ride.rideAccelS + ride.rideCruiseS;
                ride.from = at;
                ride.to = item.to;
                ride.to.x = at.x;
                ride.to.y = at.y;
                ride.heading0 = ride.heading1 = heading;
                out.m_spans.push_back(ride);
                t = ride.t1;
                at = ride.to;
                stand(options.elevatorDoorS);
                break;
            }
            case PlanItemKind::Walk:
                break;
        }
    }
    flushRun();
    stand(options.standAtEndS);
    out.m_duration = t;
    return out;
}

}  // namespace libfloor::rt
