// SPDX-License-Identifier: Apache-2.0
#include <libfloor_rt/localizer/particle_filter.hpp>

#include <libfloor_rt/localizer/observation_likelihoods.hpp>
#include <libfloor_rt/localizer/random_stream.hpp>
#include <libfloor_rt/localizer/resampling.hpp>
#include <libfloor_rt/portable_math.hpp>
#include <libfloor_rt/sensors/angles.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>

namespace libfloor::rt {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
// Streams of the recovery's per-particle draws must not collide with those of the updates.
constexpr std::uint64_t kRecoveryStream = 0x5245534545440000ull;

}  // namespace

ParticleFilter::ParticleFilter(const LocalizerMap& map, const LocalizerConfig& config)
    : m_map(map), m_config(config), m_locator(map.mesh), m_sampler(map.mesh), m_elevators(buildElevatorIndex(map.mesh)),
      m_cluster(map, config.clusterCellM, config.clusterRadiusM), m_runner(config.threads), m_random(config.seed),
      m_smoother(config.smoothingLag),
      m_trackRecorder(config.recordForSmoothing ? config.smoothingParticles : 0, config.smoothingMaxUpdates, config.seed),
      m_rssiOffset(config.rssiOffset), m_floorEvidence(map, config.floorEvidence), m_wifiModel(wifiLikelihoodModelOf(config)) {
    if (m_config.particleCount == 0) m_config.particleCount = 1;
    if (m_config.transition == TransitionModel::GridRandomWalk && (!map.hasGrid || map.grid.vertices.empty()))
        m_config.transition = TransitionModel::Mesh;  // checkLocalizerMap reports it; never walk a missing grid
}

Particle ParticleFilter::uniformParticle(std::mt19937_64& random) const {
    Particle p;
    if (m_config.transition == TransitionModel::GridRandomWalk) {
        const std::size_t count = m_map.grid.vertices.size();
        const auto v = static_cast<std::uint32_t>(std::min<std::size_t>(count - 1, static_cast<std::size_t>(uniformFrom(random) * count)));
        const NavPoint at = m_map.grid.position(v);
        p.x = at.x;
        p.y = at.y;
        p.z = at.z;
        p.cell = v;
    } else {
        const double pick = uniformFrom(random), u = uniformFrom(random), v = uniformFrom(random);
        const NavLocation at = m_sampler.sample(pick, u, v);
        p.x = at.position.x;
        p.y = at.position.y;
        p.z = at.position.z;
        p.cell = at.triangle;
        for (int i = 0; i < 3; ++i) p.barycentric[i] = static_cast<float>(at.barycentric[i]);
    }
    p.heading = wrapAngle(uniformFrom(random) * kTwoPi);
    p.floor = floorOfHeight(m_map, p.z);
    p.zAnchor = p.z;
    RandomStream errors(random(), 0, 0);
    drawSensorErrors(p, m_config, errors);
    return p;
}

void ParticleFilter::initializeUniform() {
    const std::size_t n = m_config.particleCount;
    m_particles.resize(n);
    for (Particle& p : m_particles) {
        p = uniformParticle(m_random);
        p.weight = 1.0 / static_cast<double>(n);
    }
    m_initialized = true;
    m_firstFixUpdate.reset();
    m_awaitingFirstScan = m_config.wifiInitialization;
    m_floorEvidence.reset();
    m_baroReference.reset();
    m_smoother.clear();
    m_trackRecorder.markRestart();
    computeEstimate(m_estimate.tMs);
}

bool ParticleFilter::initializeAt(double x, double y, int floor, std::optional<double> headingRad, double radiusM) {
    if (!std::isfinite(x) || !std::isfinite(y) || floor < 0 || static_cast<std::size_t>(floor) >= std::max<std::size_t>(1, m_map.floorElevations.size()))
        return false;
    const double z = m_map.floorElevations.empty() ? 0.0 : m_map.floorElevations[static_cast<std::size_t>(floor)];
    const bool grid = m_config.transition == TransitionModel::GridRandomWalk;
    const auto place = [&](double px, double py, Particle& p) {
        if (grid) {
            const std::uint32_t v = m_map.grid.findVertex(px, py, z, 1.5);
            if (v == kNoVertex) return false;
            const NavPoint at = m_map.grid.position(v);
            p.x = at.x;
            p.y = at.y;
            p.z = at.z;
            p.cell = v;
            return true;
        }
        const std::optional<NavLocation> at = m_locator.locate({px, py, z}, 1.5);
        if (!at) return false;
        p.x = at->position.x;
        p.y = at->position.y;
        p.z = at->position.z;
        p.cell = at->triangle;
        for (int i = 0; i < 3; ++i) p.barycentric[i] = static_cast<float>(at->barycentric[i]);
        return true;
    };
    Particle centre;
    if (!place(x, y, centre)) return false;
    const std::size_t n = m_config.particleCount;
    std::vector<Particle> particles(n);
    for (Particle& p : particles) {
        p = centre;
        // A point within the radius on walkable ground; a few tries, then the centre itself.
        for (int attempt = 0; attempt < 16; ++attempt) {
            const double r = radiusM * std::sqrt(uniformFrom(m_random));
            const double a = uniformFrom(m_random) * kTwoPi;
            if (place(x + r * portable::cos(a), y + r * portable::sin(a), p)) break;
            p = centre;
        }
        p.heading = headingRad ? wrapAngle(*headingRad) : wrapAngle(uniformFrom(m_random) * kTwoPi);
        RandomStream errors(m_random(), 0, 0);
        drawSensorErrors(p, m_config, errors);
        p.floor = floorOfHeight(m_map, p.z);
        p.zAnchor = p.z;
        p.weight = 1.0 / static_cast<double>(n);
    }
    m_particles.swap(particles);
    m_initialized = true;
    m_firstFixUpdate = m_update + 1;  // a known start: every update from the next on
    m_awaitingFirstScan = false;
    m_baroReference.reset();
    m_smoother.clear();
    m_trackRecorder.markRestart();
    computeEstimate(m_estimate.tMs);
    return true;
}

void ParticleFilter::setDestinationField(std::vector<float> distanceAtVertex) { m_destination = std::move(distanceAtVertex); }

double ParticleFilter::destinationAt(const Particle& p) const noexcept {
    if (m_config.transition == TransitionModel::GridRandomWalk)
        return p.cell < m_destination.size() ? m_destination[p.cell] : 0.0;
    const NavTriangle& t = m_map.mesh.triangles[p.cell];
    double d = 0.0;
    for (int i = 0; i < 3; ++i) d += p.barycentric[i] * (t.v[i] < m_destination.size() ? m_destination[t.v[i]] : 0.0);
    return d;
}

void ParticleFilter::prepareWifi(const WifiObservation& observation, std::span<const Particle> particles) {
    const bool grid = m_config.transition == TransitionModel::GridRandomWalk;
    const WifiPredictionView& view = grid ? m_map.gridPredictions : m_map.meshPredictions;
    if (particles.data() == m_particles.data()) {  // a new scan
        ScanLevel level;
        if (m_config.estimateRssiOffset) {
            const double bias = m_config.rssiOffset.mapBiasSigmaDb;
            m_wifiModel.commonModeVarianceDb2 = m_rssiOffset.sigmaDb() * m_rssiOffset.sigmaDb() + bias * bias;
            level = {m_rssiOffset.offsetDb(), m_config.rssiOffset.minPredictedDbm};
        }
        m_wifi.begin(view, observation, m_wifiModel, level);
        m_wifiFilled = 0;
        m_scanLevel = level;
    }
    for (const Particle& p : particles) {
        if (grid) {
            m_wifi.markPoint(p.cell);
        } else {
            for (const std::uint32_t v : m_map.mesh.triangles[p.cell].v) m_wifi.markPoint(v);
        }
    }
    const std::size_t first = m_wifiFilled;
    m_runner.run(m_wifi.markedCount() - first, [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i) m_wifi.fillRow(first + i);
    }, 64);
    m_wifiFilled = m_wifi.markedCount();
}

double ParticleFilter::wifiSquaredResidual(const Particle& p) const noexcept {
    if (m_config.transition == TransitionModel::GridRandomWalk) return m_wifi.squaredResidual(p.cell);
    return m_wifi.squaredResidual(m_map.mesh.triangles[p.cell].v, p.barycentric);
}

void ParticleFilter::updateRssiOffset() {
    const bool grid = m_config.transition == TransitionModel::GridRandomWalk;
    const std::size_t n = m_particles.size();
    m_offsetResidual.resize(n);
    m_offsetWeight.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const Particle& p = m_particles[i];
        m_offsetWeight[i] = p.weight;
        m_offsetResidual[i] = grid ? m_wifi.meanPredictedResidual(p.cell)
                                   : m_wifi.meanPredictedResidual(m_map.mesh.triangles[p.cell].v, p.barycentric);
    }
    m_rssiOffset.update(m_offsetResidual, m_offsetWeight, m_wifi.apCount(), m_wifiModel.sigmaDb);
}

double ParticleFilter::wifiLogLikelihood(const Particle& p, double& squared) const noexcept {
    if (m_config.transition == TransitionModel::GridRandomWalk) return m_wifi.logLikelihood(p.cell, m_wifiModel, squared);
    return m_wifi.logLikelihood(m_map.mesh.triangles[p.cell].v, p.barycentric, m_wifiModel, squared);
}

namespace {

// The σ of the heading a prediction drew (motion_models.cpp), for the smoother's density.
double headingSigmaOf(const MotionInput& motion, const LocalizerConfig& motionConfig) noexcept {
    if (!motion.absoluteHeading) return motionConfig.turnSigmaRad;
    return portable::hypot(motionConfig.absoluteHeadingSigmaRad, motionConfig.headingBiasWalkRad);
}

}  // namespace

void ParticleFilter::update(const FilterObservations& obs) {
    if (!m_initialized) initializeUniform();
    ++m_update;
    m_report = {};
    m_report.update = m_update;
    const std::size_t n = m_particles.size();
    const bool grid = m_config.transition == TransitionModel::GridRandomWalk;

    // Barometer reference: set at the first reading, moved on while the pressure is steady so
    // that weather drift does not accumulate (the particles' anchors move with it).
    std::optional<double> climb;
    if (m_config.useBarometer && obs.barometricAltitudeM && std::isfinite(*obs.barometricAltitudeM)) {
        const bool rebase = !m_baroReference ||
                            (obs.barometerSteady && static_cast<double>(obs.tMs - m_baroReferenceMs) >= m_config.barometerRebaseS * 1000.0);
        if (rebase) {
            m_baroReference = *obs.barometricAltitudeM;
            m_baroReferenceMs = obs.tMs;
            for (Particle& p : m_particles) p.zAnchor = p.z;
        }
        climb = *obs.barometricAltitudeM - *m_baroReference;
    }

    // ---- prediction
    LocalizerConfig motionConfig = m_config;
    motionConfig.turnSigmaRad *= m_turnBoost;  // raised for one update after a deadlock (L9247)
    motionConfig.absoluteHeadingSigmaRad *= m_turnBoost;
    m_turnBoost = 1.0;
    // Only what the evaluation compares against: the height (activity) and the distance to the
    // destination (navigation prior) before the move; copying whole particles cost 10 % of an update.
    const bool useDestination = !m_destination.empty() && obs.motion.step;
    m_previousZ.resize(n);
    m_previousDestination.resize(useDestination ? n : 0);
    for (std::size_t i = 0; i < n; ++i) m_previousZ[i] = m_particles[i].z;
    if (useDestination)
        for (std::size_t i = 0; i < n; ++i) m_previousDestination[i] = destinationAt(m_particles[i]);
    m_blocked.assign(n, 0);
    m_rode.assign(n, 0);
    const bool elevators = climb && !grid && !m_elevators.stops.empty();
    const auto afterMove = [&](std::size_t i, bool moved, RandomStream& random) {
        Particle& p = m_particles[i];
        m_blocked[i] = moved ? 0 : 1;
        if (elevators && rideElevator(p, p.zAnchor + *climb, m_config.elevatorMarginM, m_elevators, m_map, random)) {
            m_rode[i] = 1;
            m_blocked[i] = 0;
        }
    };
    m_runner.run(n, [&](std::size_t begin, std::size_t end) {
        if (grid) {
            for (std::size_t i = begin; i < end; ++i) {
                RandomStream random(m_config.seed, m_update, i);
                afterMove(i, predictOnGrid(m_particles[i], obs.motion, motionConfig, m_map, random), random);
            }
            return;
        }
        // A block's draws first, then its moves (MeshMoveDraws): each particle's own stream, in
        // the same order as drawing and moving one particle at a time.
        constexpr std::size_t kBlock = 32;
        std::optional<RandomStream> streams[kBlock];
        MeshMoveDraws draws[kBlock];
        for (std::size_t first = begin; first < end; first += kBlock) {
            const std::size_t count = std::min(kBlock, end - first);
            for (std::size_t j = 0; j < count; ++j) {
                streams[j].emplace(m_config.seed, m_update, first + j);
                draws[j] = drawMeshMove(obs.motion, motionConfig, *streams[j]);
            }
            for (std::size_t j = 0; j < count; ++j) {
                const bool moved = predictOnMesh(m_particles[first + j], obs.motion, motionConfig, m_locator, m_map, draws[j], *streams[j]);
                afterMove(first + j, moved, *streams[j]);
            }
        }
    });
    for (std::size_t i = 0; i < n; ++i) {
        m_report.blocked += m_blocked[i];
        m_report.elevatorRides += m_rode[i];
    }

    // ---- evaluation
    const WifiPredictionView& wifiView = grid ? m_map.gridPredictions : m_map.meshPredictions;
    bool useWifi = false;
    if (m_config.useWifi && obs.wifi && wifiView.pointCount > 0 && obs.wifi->readings.size() >= m_config.wifiMinAps) {
        m_report.wifiQuality = wifiQuality(*obs.wifi, m_config.wifiQualityMinDbm, m_config.wifiQualityMaxDbm);
        useWifi = m_report.wifiQuality >= m_config.wifiQualityCutoff;
    }
    if (useWifi) {
        prepareWifi(*obs.wifi, m_particles);
        useWifi = m_wifi.apCount() >= m_config.wifiMinAps;
    }
    m_report.wifiUsed = useWifi;
    m_report.compassUsed = m_config.useCompass && obs.compassHeading.has_value();
    if (m_report.compassUsed) m_report.compassHeading = *obs.compassHeading;
    const double apCount = static_cast<double>(std::max<std::size_t>(1, m_wifi.apCount()));
    const bool useBle = m_config.useBle && !obs.ble.empty();
    const bool useGps = m_config.useGps && obs.gps.has_value();
    if (!m_firstFixUpdate && (useWifi || useBle || useGps)) m_firstFixUpdate = m_update;
    // Per-update constants of the terms, worked out once rather than per particle.
    const double logMatch = portable::log(m_config.activityMatch), logMiss = portable::log(1.0 - m_config.activityMatch);
    const RegionLogDensity compassDensity(0.5 * m_config.compassWidthRad);
    const double logCloser = useDestination ? portable::log(m_config.destinationKappa) : 0.0;
    const double logFarther = useDestination ? portable::log(1.0 - m_config.destinationKappa) : 0.0;
    m_logLikelihood.assign(n, 0.0);
    m_wifiRms.assign(n, 0.0);
    m_baroResidual.assign(n, 0.0);
    m_runner.run(n, [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i) {
            const Particle& p = m_particles[i];
            double ll = 0.0;
            if (m_config.useCompass && obs.compassHeading)
                ll += compassLogLikelihood(p.heading, *obs.compassHeading, compassDensity);
            if (m_config.useActivity && obs.activity) {
                const NavSurfaceClass ground = grid ? m_map.grid.surfaceClass(p.cell)
                                                    : static_cast<NavSurfaceClass>(m_map.mesh.triangles[p.cell].surfaceClass);
                const double a = activityLikelihood(*obs.activity, ground, p.z - m_previousZ[i], m_config.activityMatch);
                ll += a == m_config.activityMatch ? logMatch : logMiss;
            }
            if (climb) {
                m_baroResidual[i] = (p.z - p.zAnchor) - *climb;
                ll += gaussianLog(m_baroResidual[i], m_config.barometerSigmaM);
            }
            if (useWifi) {
                double squared = 0.0;
                ll += m_config.wifiLikelihoodExponent * wifiLogLikelihood(p, squared);
                m_wifiRms[i] = std::sqrt(squared / apCount);
            }
            if (useBle) {
                for (const BleObservation& b : obs.ble) {
                    const LocalizerBeacon& beacon = m_map.beacons[b.beacon];
                    const double d = std::sqrt((p.x - beacon.x) * (p.x - beacon.x) + (p.y - beacon.y) * (p.y - beacon.y) +
                                               (p.z - beacon.z) * (p.z - beacon.z));
                    ll += gaussianLog(b.rssi - logDistanceRssi(beacon.txPower, beacon.exponent, d), m_config.bleSigmaDb);
                }
            }
            if (useGps) {
                const double dx = p.x - obs.gps->x, dy = p.y - obs.gps->y;
                ll -= 0.5 * (dx * dx + dy * dy) / (obs.gps->sigmaM * obs.gps->sigmaM);
            }
            if (useDestination) {
                // (3.43): moving closer to the destination is κ_dest likely.
                ll += destinationAt(p) < m_previousDestination[i] ? logCloser : logFarther;
            }
            m_logLikelihood[i] = ll;
        }
    });

    // ---- weights: w_t = p(o|q) · w_{t−1} (4.71), impossible moves 0
    const bool allBlocked = m_report.blocked == n;
    double maxLog = -std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < n; ++i)
        if ((allBlocked || !m_blocked[i]) && m_logLikelihood[i] > maxLog) maxLog = m_logLikelihood[i];
    if (allBlocked) m_turnBoost = 3.0;  // everybody ran into a wall: likely a false turn, widen the next one
    for (std::size_t i = 0; i < n; ++i) {
        Particle& p = m_particles[i];
        // All blocked: they all stayed in place, which is where the walker most likely still is.
        p.weight = (!allBlocked && m_blocked[i]) ? 0.0 : p.weight * portable::exp(m_logLikelihood[i] - maxLog);
    }
    if (normalizeWeights(m_particles) == 0.0) {
        // The observation contradicts every weighted particle so strongly that the product
        // underflowed: keep the likelihood alone.
        for (std::size_t i = 0; i < n; ++i)
            m_particles[i].weight = (!allBlocked && m_blocked[i]) ? 0.0 : portable::exp(m_logLikelihood[i] - maxLog);
        normalizeWeights(m_particles);
    }

    if (useWifi && m_config.estimateRssiOffset) updateRssiOffset();
    m_report.rssiOffsetDb = m_config.estimateRssiOffset ? m_rssiOffset.offsetDb() : 0.0;

    // ---- lost-track detection and recovery
    if (useWifi) {
        double best = std::numeric_limits<double>::max();
        for (std::size_t i = 0; i < n; ++i)
            if (m_particles[i].weight > 0.0) best = std::min(best, m_wifiRms[i]);
        m_report.wifiBestRmsDb = best;
        m_wifiMisses = best > m_config.lostWifiRmsDb ? m_wifiMisses + 1 : 0;
    }
    if (climb) {
        double best = std::numeric_limits<double>::max();
        for (std::size_t i = 0; i < n; ++i)
            if (m_particles[i].weight > 0.0) best = std::min(best, std::abs(m_baroResidual[i]));
        m_report.barometerBestResidualM = best;
        m_barometerMisses = best > m_config.lostBarometerM ? m_barometerMisses + 1 : 0;
    }
    const double blockedShare = static_cast<double>(m_report.blocked) / static_cast<double>(n);
    m_blockedStreak = blockedShare >= m_config.lostZeroShare ? m_blockedStreak + 1 : 0;
    m_report.lost = m_blockedStreak >= 2 || m_wifiMisses >= m_config.lostWifiScans ||
                    m_barometerMisses >= m_config.lostBarometerUpdates;
    if (useWifi && m_config.useFloorEvidence && !grid) {
        m_floorEvidence.update(m_map.meshPredictions, *obs.wifi, m_wifiModel, m_scanLevel, obs.barometricAltitudeM, m_runner);
        m_report.evidenceFloor = m_floorEvidence.mostLikelyFloor();
        if (m_report.evidenceFloor >= 0)
            m_report.evidenceFloorProbability = m_floorEvidence.probabilities()[static_cast<std::size_t>(m_report.evidenceFloor)];
    }
    if (useWifi && m_awaitingFirstScan) {
        // Unknown start: the uniform cloud knew nothing, so the whole cloud is drawn from what
        // the first scan says, over every floor (the barometer has nothing to say yet).
        m_awaitingFirstScan = false;
        FilterObservations forStart;
        forStart.compassHeading = obs.compassHeading;
        forStart.wifi = obs.wifi;
        reseed(n, forStart, std::nullopt);
        m_report.reseeded = n;
    } else if (!m_report.lost && m_config.recover && useWifi && m_config.wifiReseedShare > 0.0) {
        FilterObservations forReseed;
        forReseed.compassHeading = obs.compassHeading;
        forReseed.wifi = obs.wifi;
        const auto count = static_cast<std::size_t>(std::round(m_config.wifiReseedShare * static_cast<double>(n)));
        reseed(count, forReseed, climb);
        m_report.reseeded = count;
    }
    if (useWifi && m_config.useFloorEvidence && m_config.recover && !grid && m_report.reseeded == 0) followFloorEvidence(obs, climb);
    if (m_report.lost && m_config.recover) {
        FilterObservations forReseed;
        forReseed.compassHeading = obs.compassHeading;
        forReseed.wifi = useWifi ? obs.wifi : nullptr;
        const auto count = static_cast<std::size_t>(std::round(m_config.reseedShare * static_cast<double>(n)));
        reseed(count, forReseed, climb);
        m_report.reseeded = count;
        m_wifiMisses = 0;
        m_blockedStreak = 0;
        m_barometerMisses = 0;
    }

    // ---- estimate (after evaluation, before resampling: L8763)
    computeEstimate(obs.tMs);
    m_smoother.record(obs.tMs, m_update, m_particles);
    if (m_trackRecorder.recording())
        m_trackRecorder.record(obs.tMs, m_update, {obs.motion, headingSigmaOf(obs.motion, motionConfig), climb, allBlocked, m_report.lost}, m_particles,
                               m_map.mesh);

    // ---- resampling, only when needed
    m_report.effectiveSampleSize = effectiveSampleSize(m_particles);
    if (m_report.effectiveSampleSize < m_config.resampleRatio * static_cast<double>(n)) {
        systematicAncestors(m_particles, uniformFrom(m_random), m_ancestors);
        applyAncestors(m_particles, m_ancestors, m_scratch);
        m_smoother.reorder(m_ancestors);
        m_report.resampled = true;
    }
}

void ParticleFilter::followFloorEvidence(const FilterObservations& obs, std::optional<double> climb) {
    // The cloud keeps its floor unless the evidence of the scans so far has all but ruled it out:
    // then the whole cloud is drawn again on the floor the evidence names.
    const int floor = m_report.evidenceFloor;
    if (floor < 0 || m_report.evidenceFloorProbability < m_config.floorEvidenceMoveProbability) return;
    double onFloor = 0.0, total = 0.0;
    for (const Particle& p : m_particles) {
        total += p.weight;
        if (p.floor == floor) onFloor += p.weight;
    }
    if (!(total > 0.0) || onFloor / total >= m_config.floorEvidenceCloudShare) return;
    FilterObservations forReseed;
    forReseed.compassHeading = obs.compassHeading;
    forReseed.wifi = obs.wifi;
    reseed(m_particles.size(), forReseed, climb, floor);
    m_report.reseeded = m_particles.size();
    m_report.movedToEvidenceFloor = true;
}

Particle ParticleFilter::uniformParticleOnFloor(std::mt19937_64& random, int floor) const {
    // Rejection from the uniform draw over the whole mesh: every floor holds a fair share of it.
    constexpr int kAttempts = 64;
    Particle p = uniformParticle(random);
    for (int i = 1; i < kAttempts && p.floor != floor; ++i) p = uniformParticle(random);
    return p;
}

void ParticleFilter::reseed(std::size_t count, const FilterObservations& obs, std::optional<double> climb, std::optional<int> onFloor) {
    const std::size_t n = m_particles.size();
    count = std::min(count, n);
    if (count == 0) return;
    // Replace the least likely particles (ties by index, so the choice is deterministic).
    std::vector<std::uint32_t> order(n);
    std::iota(order.begin(), order.end(), 0u);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::uint32_t a, std::uint32_t b) { return m_particles[a].weight < m_particles[b].weight; });
    // Where the cloud stood when the barometer reference was set: plus the measured climb, that
    // is the height the walker should be at now (an elevator ride the cloud missed).
    double zReference = 0.0, totalWeight = 0.0;
    for (const Particle& p : m_particles) {
        zReference += p.weight * p.zAnchor;
        totalWeight += p.weight;
    }
    if (totalWeight > 0.0) zReference /= totalWeight;

    // Many uniform candidates over the walkable area, kept in proportion to how well they explain
    // the fresh Wi-Fi scan and the barometric height; without either they stay uniform.
    const std::size_t candidates = count * std::max<std::size_t>(1, m_config.reseedCandidatesPerParticle);
    std::vector<Particle> pool(candidates);
    for (Particle& p : pool) p = onFloor ? uniformParticleOnFloor(m_random, *onFloor) : uniformParticle(m_random);
    if (obs.wifi) prepareWifi(*obs.wifi, pool);
    std::vector<double> ll(candidates, 0.0);
    double maxLog = -std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < candidates; ++k) {
        double squared = 0.0;
        if (obs.wifi) ll[k] += wifiLogLikelihood(pool[k], squared);
        // Moved to another floor on the scans' evidence, the cloud's old height says nothing.
        if (climb && totalWeight > 0.0 && !onFloor) ll[k] += gaussianLog(pool[k].z - (zReference + *climb), m_config.barometerSigmaM);
        maxLog = std::max(maxLog, ll[k]);
    }
    for (std::size_t k = 0; k < candidates; ++k) pool[k].weight = portable::exp(ll[k] - maxLog);
    normalizeWeights(pool);
    std::vector<std::uint32_t> picks;
    systematicAncestors(pool, uniformFrom(m_random), picks);  // a comb of `candidates` teeth ...
    const double weight = 1.0 / static_cast<double>(n);
    for (std::size_t k = 0; k < count; ++k) {
        // ... of which every (candidates / count)-th, so the picks spread over the whole pool.
        Particle p = pool[picks[k * candidates / count]];
        if (obs.compassHeading) {
            RandomStream random(m_config.seed ^ kRecoveryStream, m_update, k);
            p.heading = wrapAngle(*obs.compassHeading + 0.5 * random.normal());
        }
        p.weight = weight;
        // As if it had been here all along: no climb against the barometer to answer for.
        p.zAnchor = climb ? p.z - *climb : p.z;
        m_particles[order[k]] = p;
    }
    normalizeWeights(m_particles);
}

std::size_t ParticleFilter::workingSetBytes() const noexcept {
    const auto bytes = [](const auto& v) { return v.capacity() * sizeof(v[0]); };
    return m_floorEvidence.workingSetBytes() + bytes(m_particles) + bytes(m_scratch) + bytes(m_previousZ) + bytes(m_previousDestination) + bytes(m_rode) + bytes(m_logLikelihood) +
           bytes(m_wifiRms) + bytes(m_offsetResidual) + bytes(m_offsetWeight) + bytes(m_baroResidual) + bytes(m_blocked) + bytes(m_ancestors) + bytes(m_destination) +
           m_wifi.workingSetBytes() + m_cluster.workingSetBytes() + m_smoother.workingSetBytes() + m_trackRecorder.workingSetBytes() +
           m_elevators.stopOfTriangle.capacity() * sizeof(std::int32_t);
}

void ParticleFilter::computeEstimate(std::int64_t tMs) {
    const std::size_t floors = std::max<std::size_t>(1, m_map.floorElevations.size());
    PositionEstimate e = m_config.estimator == EstimatorKind::BestCluster ? m_cluster.estimate(m_particles, &m_locator)
                                                                          : weightedMean(m_particles, floors);
    if (!e.valid) e = weightedMean(m_particles, floors);
    e.tMs = tMs;
    e.lost = m_report.lost;
    e.fixed = fixedAt(m_update);
    e.effectiveSampleSize = effectiveSampleSize(m_particles);
    m_estimate = e;
}

}  // namespace libfloor::rt
