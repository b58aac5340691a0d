// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/localizer/localizer.hpp>

#include <algorithm>
#include <cmath>

namespace libfloor::rt {

namespace {

WifiObservationConfig wifiConfig(const LocalizerConfig& config) {
    WifiObservationConfig c;
    c.maxScanAgeMs = config.wifiMaxScanAgeMs;
    return c;
}

ECompassConfig compassConfig(const LocalizerMap& map) {
    ECompassConfig c;
    c.northAngleRad = map.northAngleRad;
    return c;
}

}  // namespace

Localizer::Localizer(const LocalizerMap& map, LocalizerConfig config)
    : m_map(map), m_config(config), m_compass(compassConfig(map)), m_bssids(bssidTableOf(map)), m_wifi(wifiConfig(config)) {
    m_detail = checkLocalizerMap(map);
    if (!m_detail.empty()) {
        m_status = Status::InvalidArgument;
        return;
    }
    if (m_config.recordForSmoothing && m_config.transition != TransitionModel::Mesh) {
        m_status = Status::InvalidArgument;
        m_detail = "off-line smoothing (recordForSmoothing) needs the mesh transition: its transition density is the mesh motion model's";
        return;
    }
    if (m_config.recordForSmoothing && m_config.smoothingParticles == 0) {
        m_status = Status::InvalidArgument;
        m_detail = "off-line smoothing (recordForSmoothing) needs smoothingParticles of at least 1";
        return;
    }
    if (m_config.transition == TransitionModel::GridRandomWalk && (!map.hasGrid || map.grid.vertices.empty())) {
        m_status = Status::InvalidArgument;
        m_detail = "the grid random-walk transition needs a navigation grid, and this map has none";
        return;
    }
    for (std::size_t b = 0; b < map.beacons.size(); ++b) m_beaconIndex.emplace_back(map.beacons[b].key, static_cast<std::uint32_t>(b));
    std::sort(m_beaconIndex.begin(), m_beaconIndex.end());
    m_filter = std::make_unique<ParticleFilter>(map, m_config);
}

Status Localizer::startAt(double x, double y, int floor, std::optional<double> headingRad, double radiusM) {
    if (!m_filter) return m_status;
    if (!m_filter->initializeAt(x, y, floor, headingRad, std::max(0.0, radiusM))) {
        m_detail = "the start (" + std::to_string(x) + ", " + std::to_string(y) + ") on floor " + std::to_string(floor) +
                   " is not on walkable ground of the map";
        return Status::InvalidArgument;
    }
    return Status::Ok;
}

void Localizer::startUniform() {
    if (m_filter) m_filter->initializeUniform();
}

double Localizer::inertialSeconds(const SensorTime& time) {
    if (!m_clockChosen) {
        m_clockChosen = true;
        m_sensorClock = time.sensorNs.has_value();
        if (m_sensorClock) m_clockOffsetS = static_cast<double>(time.tMs) * 1e-3 - static_cast<double>(*time.sensorNs) * 1e-9;
    }
    if (m_sensorClock && time.sensorNs) return static_cast<double>(*time.sensorNs) * 1e-9 + m_clockOffsetS;
    return static_cast<double>(time.tMs) * 1e-3;
}

bool Localizer::push(const SensorEvent& event) {
    if (!m_filter) return false;
    const std::int64_t tMs = timeOf(event).tMs;
    if (tMs < -kMaxEventTimeMs || tMs > kMaxEventTimeMs) return false;
    if (!m_started) {
        m_started = true;
        m_lastUpdateMs = tMs;
        if (!m_filter->initialized()) m_filter->initializeUniform();
    }
    bool updated = false;
    // Resting: a forced update once no step came for timeoutMs (heading and drift stay live).
    if (tMs - m_lastUpdateMs >= m_config.timeoutMs) {
        runUpdate(tMs, false, 0.0);
        updated = true;
    }

    if (const auto* acc = std::get_if<AccelerometerEvent>(&event)) {
        const double t = inertialSeconds(acc->time);
        m_lastInertialS = std::max(m_lastInertialS, t);
        const Vector3 a = acc->value;
        m_turns.pushAccelerometer(t, a);
        m_activity.pushAccelerometer(t, a);
        std::optional<StepEvent> step;
        m_steps.pushAccelerometer(t, a, [&](const StepEvent& s) {
            if (s.strength >= m_config.minStepStrength) step = s;
        });
        if (step) {
            runUpdate(tMs, true, step->strength);
            updated = true;
        }
    } else if (const auto* gyro = std::get_if<GyroscopeEvent>(&event)) {
        const double t = inertialSeconds(gyro->time);
        m_lastInertialS = std::max(m_lastInertialS, t);
        m_turns.pushGyroscope(t, gyro->value);
    } else if (const auto* rot = std::get_if<RotationVectorEvent>(&event)) {
        if (m_config.useRotationVector) m_rotation.push(inertialSeconds(rot->time), rot->value);
    } else if (const auto* mag = std::get_if<MagnetometerEvent>(&event)) {
        if (m_turns.orientation().initialized())
            m_compass.pushMagnetometer(inertialSeconds(mag->time), mag->value, m_turns.orientation().upInDevice(),
                                       m_turns.totalHeadingChange());
    } else if (const auto* baro = std::get_if<BarometerEvent>(&event)) {
        const double t = inertialSeconds(baro->time);
        if (const auto reading = m_altimeter.pushPressure(t, baro->pressureHpa)) {
            m_altitudes.emplace_back(t, reading->relativeAltitudeM);
            while (!m_altitudes.empty() && m_altitudes.front().first < t - 3.0) m_altitudes.pop_front();
        }
        if (const auto activity = m_activity.pushPressure(t, baro->pressureHpa)) m_lastActivity = activity;
    } else if (const auto* scan = std::get_if<WifiScanEvent>(&event)) {
        m_wifi.onScan(*scan, m_bssids);
    } else if (const auto* ble = std::get_if<BleBeaconEvent>(&event)) {
        m_beacons.onReading(*ble);
    } else if (const auto* fix = std::get_if<GpsFixEvent>(&event)) {
        m_gps.onFix(*fix);
    }
    return updated;
}

void Localizer::runUpdate(std::int64_t tMs, bool step, double strength) {
    FilterObservations obs;
    obs.tMs = tMs;
    obs.motion.step = step;
    obs.motion.strength = step ? strength : 0.0;
    obs.motion.headingChange = m_turns.takeHeadingChange();

    const double nowS = m_lastInertialS;
    if (const auto azimuth = m_rotation.take(nowS, m_config.rotationVectorMaxAgeS))
        obs.motion.absoluteHeading = planHeadingOfAzimuth(*azimuth, m_map.northAngleRad);
    // The rotation vector already holds the compass: weighing the eCompass too would count it twice.
    if (const auto& c = m_compass.last();
        !obs.motion.absoluteHeading && c && c->stable && nowS - c->tS <= static_cast<double>(m_config.compassMaxAgeMs) * 1e-3)
        obs.compassHeading = c->headingRad;

    if (m_lastActivity && nowS - m_lastActivity->tS <= 2.0) {
        obs.activity = m_lastActivity->activity;
    } else if (!m_altimeter.last()) {
        // No barometer: standing and walking can still be told apart.
        if (const auto a = m_activity.classifyNow(nowS)) obs.activity = a->activity;
    }

    if (const auto& alt = m_altimeter.last()) {
        obs.barometricAltitudeM = alt->relativeAltitudeM;
        if (!m_altitudes.empty()) {
            const auto [lo, hi] = std::minmax_element(m_altitudes.begin(), m_altitudes.end(),
                                                      [](const auto& a, const auto& b) { return a.second < b.second; });
            obs.barometerSteady = hi->second - lo->second < 0.5 && m_altitudes.back().first - m_altitudes.front().first >= 2.0;
        }
    }

    obs.wifi = m_wifi.take(tMs);

    if (!m_beaconIndex.empty()) {
        m_beacons.collect(tMs, m_beaconScratch);
        for (const BeaconReading& r : m_beaconScratch) {
            const auto it = std::lower_bound(m_beaconIndex.begin(), m_beaconIndex.end(), r.key,
                                             [](const auto& entry, const std::string& key) { return entry.first < key; });
            if (it != m_beaconIndex.end() && it->first == r.key) obs.ble.push_back({it->second, static_cast<double>(r.rssi)});
        }
    }

    if (m_map.geo) {
        if (const auto fix = m_gps.take(tMs)) {
            const PlanPosition p = toPlan(*m_map.geo, fix->latitudeDeg, fix->longitudeDeg, fix->altitudeM.value_or(m_map.geo->altitudeM));
            obs.gps = GpsObservation{p.x, p.y, std::max(fix->accuracyM, m_config.gpsMinSigmaM)};
        }
    }

    m_filter->update(obs);
    m_lastUpdateMs = tMs;
}

const PositionEstimate& Localizer::estimate() const noexcept { return m_filter ? m_filter->estimate() : m_none; }

std::span<const Particle> Localizer::particles() const noexcept {
    return m_filter ? m_filter->particles() : std::span<const Particle>{};
}

const UpdateReport& Localizer::lastReport() const noexcept { return m_filter ? m_filter->lastReport() : m_noReport; }

// A smoothed estimate has a fix where the filter's estimate of the same update had one.
std::optional<FixedLagSmoother::Smoothed> Localizer::smoothedEstimate() const {
    if (!m_filter) return std::nullopt;
    std::optional<FixedLagSmoother::Smoothed> s = m_filter->smoothedEstimate();
    if (s) s->estimate.fixed = m_filter->fixedAt(s->update);
    return s;
}

std::vector<FixedLagSmoother::Smoothed> Localizer::flushSmoothed() const {
    if (!m_filter) return {};
    std::vector<FixedLagSmoother::Smoothed> out = m_filter->smoother().flush(m_filter->particles(), m_map.floorElevations.size());
    for (FixedLagSmoother::Smoothed& s : out) s.estimate.fixed = m_filter->fixedAt(s.update);
    return out;
}

SmoothedTrack Localizer::smoothTrack() const {
    if (!m_filter) return {};
    SmoothedTrack track = m_filter->trackRecorder().smooth(m_map, m_filter->locator(), m_filter->config(), m_config.threads);
    for (SmoothedEstimate& s : track.estimates) s.estimate.fixed = m_filter->fixedAt(s.update);
    return track;
}

Status Localizer::setDestination(const DestinationField& field) {
    if (!m_filter) return m_status;
    if (!field.ok()) {
        m_detail = "destination: " + field.message();
        return Status::InvalidArgument;
    }
    if (m_config.transition != TransitionModel::Mesh || field.vertexDistances().size() != m_map.mesh.vertices.size()) {
        m_detail = "destination: the field has " + std::to_string(field.vertexDistances().size()) +
                   " values, the navigation mesh " + std::to_string(m_map.mesh.vertices.size()) + " vertices";
        return Status::InvalidArgument;
    }
    const auto d = field.vertexDistances();
    m_filter->setDestinationField(std::vector<float>(d.begin(), d.end()));
    return Status::Ok;
}

void Localizer::setDestinationField(std::vector<float> distanceAtVertex) {
    if (m_filter) m_filter->setDestinationField(std::move(distanceAtVertex));
}

}  // namespace libfloor::rt
