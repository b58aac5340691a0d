// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/evaluation/walk_replay.hpp>

#include <libfloor_rt/localizer/localizer.hpp>

#include <map>

namespace libfloor::rt {

namespace {

// False (with the status and reason in `out`) when the localizer cannot run from that start.
bool started(Localizer& localizer, std::optional<KnownStart> start, ReplayedTrack& out) {
    if (localizer.status() != Status::Ok) {
        out.status = localizer.status();
        out.detail = localizer.detail();
        return false;
    }
    if (start && localizer.startAt(start->x, start->y, start->floor) != Status::Ok) {
        out.status = Status::InvalidArgument;
        out.detail = localizer.detail();
        return false;
    }
    return true;
}

void recordUpdate(const Localizer& localizer, ReplayedTrack& out) {
    const PositionEstimate& e = localizer.estimate();
    const UpdateReport& report = localizer.lastReport();
    out.track.push_back({e.tMs, e.x, e.y, e.floor, e.lost, e.fixed});
    out.lostUpdates += report.lost;
    out.reseeds += report.lost && report.reseeded > 0;
    out.elevatorRides += report.elevatorRides;
}

// The real-time point of `update` takes the smoothed position and floor (its time and lost flag stay).
void placeSmoothed(ReplayedTrack& out, const std::map<std::uint64_t, std::size_t>& pointOfUpdate, std::uint64_t update,
                   const PositionEstimate& estimate) {
    const auto it = pointOfUpdate.find(update);
    if (it == pointOfUpdate.end()) return;
    TrackPoint& p = out.track[it->second];
    p.x = estimate.x;
    p.y = estimate.y;
    p.floor = estimate.floor;
    p.fixed = estimate.fixed;
}

}  // namespace

ReplayedTrack replayTrack(const LocalizerMap& map, const SensorEventLog& log, const LocalizerConfig& config,
                          std::optional<KnownStart> start) {
    ReplayedTrack out;
    Localizer localizer(map, config);
    if (!started(localizer, start, out)) return out;
    for (const SensorEvent& e : log.events)
        if (localizer.push(e)) recordUpdate(localizer, out);
    return out;
}

std::string_view toString(SmoothingMode mode) noexcept {
    switch (mode) {
        case SmoothingMode::None: return "none";
        case SmoothingMode::FixedLag: return "fixed-lag";
        case SmoothingMode::Full: return "full";
    }
    return "none";
}

std::optional<SmoothingMode> smoothingModeFromName(std::string_view name) noexcept {
    if (name == "none") return SmoothingMode::None;
    if (name == "fixed-lag") return SmoothingMode::FixedLag;
    if (name == "full") return SmoothingMode::Full;
    return std::nullopt;
}

ReplayedTrack smoothedTrackOf(const SmoothingRequest& request, const LocalizerMap& map, const SensorEventLog& log,
                              const LocalizerConfig& config, std::optional<KnownStart> start) {
    switch (request.mode) {
        case SmoothingMode::None: return replayTrack(map, log, config, start);
        case SmoothingMode::FixedLag: {
            LocalizerConfig smoothing = config;
            smoothing.smoothingLag = request.lag;
            ReplayedTrack out;
            Localizer localizer(map, smoothing);
            if (!started(localizer, start, out)) return out;
            // Each real-time point's position is replaced by its smoothed one when the smoother
            // gives it out, `lag` updates later (the last ones when the log ends).
            std::map<std::uint64_t, std::size_t> pointOfUpdate;
            const auto place = [&](const FixedLagSmoother::Smoothed& s) { placeSmoothed(out, pointOfUpdate, s.update, s.estimate); };
            for (const SensorEvent& e : log.events) {
                if (!localizer.push(e)) continue;
                pointOfUpdate[localizer.updateCount()] = out.track.size();
                recordUpdate(localizer, out);
                if (const auto s = localizer.smoothedEstimate()) place(*s);
            }
            for (const FixedLagSmoother::Smoothed& s : localizer.flushSmoothed()) place(s);
            return out;
        }
        case SmoothingMode::Full: {
            LocalizerConfig recording = config;
            recording.recordForSmoothing = true;
            ReplayedTrack out;
            Localizer localizer(map, recording);
            if (!started(localizer, start, out)) return out;
            std::map<std::uint64_t, std::size_t> pointOfUpdate;
            for (const SensorEvent& e : log.events) {
                if (!localizer.push(e)) continue;
                pointOfUpdate[localizer.updateCount()] = out.track.size();
                recordUpdate(localizer, out);
            }
            // Updates past the recorder's limit keep their real-time estimate.
            for (const SmoothedEstimate& s : localizer.smoothTrack().estimates) placeSmoothed(out, pointOfUpdate, s.update, s.estimate);
            return out;
        }
    }
    return replayTrack(map, log, config, start);
}

}  // namespace libfloor::rt
