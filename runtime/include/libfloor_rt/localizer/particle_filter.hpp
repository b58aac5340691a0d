// SPDX-License-Identifier: Apache-2.0
#pragma once

// The particle filter (thesis 4.5, 5.2; final system 6.4) on a LocalizerMap. One update:
//   predict (step + gyroscope turn; mesh move or grid walk; elevator rides by the barometer)
//   → evaluate (eCompass, activity vs ground, barometer, Wi-Fi against the precomputed
//     predictions with the quality gate (5.2), BLE, GPS, navigation prior)
//   → normalize → lost-track check and recovery → estimate → resample if N_eff < ratio · N.
// Impossible moves keep the particle in place with weight 0 (L12676). The filter takes
// ready-made observations (FilterObservations); Localizer turns raw sensor events into them.
//
// Deterministic: per-particle random streams from (seed, update, index), global draws from a
// std::mt19937_64 seeded once, no iteration over unordered containers; the same seed gives the
// same particles for any thread count.

#include <libfloor_rt/localizer/backward_smoother.hpp>
#include <libfloor_rt/localizer/estimators.hpp>
#include <libfloor_rt/localizer/fixed_lag_smoother.hpp>
#include <libfloor_rt/localizer/floor_evidence.hpp>
#include <libfloor_rt/localizer/localizer_config.hpp>
#include <libfloor_rt/localizer/localizer_map.hpp>
#include <libfloor_rt/localizer/motion_models.hpp>
#include <libfloor_rt/localizer/parallel_runner.hpp>
#include <libfloor_rt/localizer/particle.hpp>
#include <libfloor_rt/localizer/rssi_offset.hpp>
#include <libfloor_rt/localizer/wifi_residuals.hpp>
#include <libfloor_rt/nav_mesh_locator.hpp>
#include <libfloor_rt/nav_mesh_sampler.hpp>
#include <libfloor_rt/sensors/activity_detector.hpp>
#include <libfloor_rt/sensors/wifi_observation.hpp>

#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <span>
#include <vector>

namespace libfloor::rt {

struct BleObservation {
    std::uint32_t beacon = 0;  // index into LocalizerMap::beacons
    double rssi = 0.0;
};

struct GpsObservation {
    double x = 0.0;
    double y = 0.0;
    double sigmaM = 10.0;
};

// Everything one update uses. Optional parts are absent when the sensor has nothing fresh.
struct FilterObservations {
    std::int64_t tMs = 0;
    MotionInput motion;
    std::optional<double> compassHeading;       // stable and recent only
    std::optional<Activity> activity;
    std::optional<double> barometricAltitudeM;  // relative altitude, any fixed reference
    bool barometerSteady = false;               // no climb in the last seconds: the reference may move
    const WifiObservation* wifi = nullptr;      // a fresh scan, used once
    std::vector<BleObservation> ble;
    std::optional<GpsObservation> gps;
};

// What the last update did, for replay statistics and tests.
struct UpdateReport {
    std::uint64_t update = 0;
    std::size_t blocked = 0;         // particles whose move was impossible
    bool wifiUsed = false;
    bool compassUsed = false;
    double compassHeading = 0.0;     // radians, when used
    double wifiQuality = 0.0;
    double wifiBestRmsDb = 0.0;      // smallest RMS residual over the particles
    double rssiOffsetDb = 0.0;       // the phone's estimated offset after this update (0 when off)
    double barometerBestResidualM = 0.0;  // smallest |particle climb − barometric climb|
    bool resampled = false;
    bool lost = false;               // the deadlock detector fired
    std::size_t reseeded = 0;        // particles re-drawn by the recovery (or by the start from the first scan)
    // The floor evidence (floor_evidence.hpp) after this update: its most likely floor (-1 before
    // the first scan) and that floor's probability; whether the cloud was moved onto it.
    int evidenceFloor = -1;
    double evidenceFloorProbability = 0.0;
    bool movedToEvidenceFloor = false;
    std::size_t elevatorRides = 0;
    double effectiveSampleSize = 0.0;
};

class ParticleFilter {
public:
    // The map (and what it views) must outlive the filter. checkLocalizerMap(map) must be empty.
    ParticleFilter(const LocalizerMap& map, const LocalizerConfig& config);

    // Unknown start: uniform over the walkable area of every floor (area-weighted triangles, or
    // grid vertices), heading U(0, 2π), w = 1/N ((4.64), L9283).
    void initializeUniform();
    // Known start: within `radiusM` of (x, y) on `floor`, heading given or uniform. False (and
    // nothing changed) when no walkable ground is near.
    bool initializeAt(double x, double y, int floor, std::optional<double> headingRad, double radiusM = 1.0);

    void update(const FilterObservations& observations);

    // Navigation prior (3.43): distance to the destination at every vertex of the transition's
    // spatial model (mesh vertices, or grid vertices); empty clears it.
    void setDestinationField(std::vector<float> distanceAtVertex);
    bool hasDestination() const noexcept { return !m_destination.empty(); }

    bool initialized() const noexcept { return m_initialized; }
    std::span<const Particle> particles() const noexcept { return m_particles; }
    const PositionEstimate& estimate() const noexcept { return m_estimate; }
    // Whether the estimate of `update` rested on evidence of position (PositionEstimate::fixed):
    // for smoothed estimates, which the filter's own estimate of that update does not carry.
    bool fixedAt(std::uint64_t update) const noexcept { return m_firstFixUpdate && update >= *m_firstFixUpdate; }
    const UpdateReport& lastReport() const noexcept { return m_report; }
    std::uint64_t updateCount() const noexcept { return m_update; }
    const FixedLagSmoother& smoother() const noexcept { return m_smoother; }
    std::optional<FixedLagSmoother::Smoothed> smoothedEstimate() const {
        return m_smoother.smoothed(m_particles, m_map.floorElevations.size());
    }
    // With recordForSmoothing: every update's particles and control, for the off-line smoother.
    const BackwardSmoother& trackRecorder() const noexcept { return m_trackRecorder; }
    const LocalizerConfig& config() const noexcept { return m_config; }
    const NavMeshLocator& locator() const noexcept { return m_locator; }
    unsigned threadCount() const noexcept { return m_runner.threadCount(); }
    // Bytes the filter holds per its own buffers (particles, scratch, per-particle terms, Wi-Fi
    // residual cache, cluster grid, smoother histories); the map is not counted.
    std::size_t workingSetBytes() const noexcept;

private:
    Particle uniformParticle(std::mt19937_64& random) const;
    void prepareWifi(const WifiObservation& observation, std::span<const Particle> particles);
    double wifiSquaredResidual(const Particle& p) const noexcept;
    double wifiLogLikelihood(const Particle& p, double& squared) const noexcept;
    // Replaces the `count` least likely particles by draws from the observations' likelihood;
    // on `onFloor` only when given.
    void reseed(std::size_t count, const FilterObservations& observations, std::optional<double> climb,
                std::optional<int> onFloor = std::nullopt);
    Particle uniformParticleOnFloor(std::mt19937_64& random, int floor) const;
    void followFloorEvidence(const FilterObservations& observations, std::optional<double> climb);
    void updateRssiOffset();
    void computeEstimate(std::int64_t tMs);
    double destinationAt(const Particle& p) const noexcept;

    const LocalizerMap& m_map;
    LocalizerConfig m_config;
    NavMeshLocator m_locator;
    NavMeshSampler m_sampler;
    ElevatorIndex m_elevators;
    ClusterEstimator m_cluster;
    ParallelRunner m_runner;
    std::mt19937_64 m_random;
    WifiResiduals m_wifi;
    std::size_t m_wifiFilled = 0;  // rows of m_wifi computed so far in this scan
    RssiOffsetEstimator m_rssiOffset;
    ScanLevel m_scanLevel;  // the offset and AP selection of the current scan (prepareWifi)
    FloorEvidence m_floorEvidence;
    FixedLagSmoother m_smoother;
    BackwardSmoother m_trackRecorder;

    std::vector<Particle> m_particles;
    std::vector<Particle> m_scratch;
    std::vector<double> m_previousZ;
    std::vector<double> m_previousDestination;
    std::vector<std::uint8_t> m_rode;
    std::vector<double> m_logLikelihood;
    std::vector<double> m_wifiRms;
    std::vector<double> m_offsetResidual;  // per particle, for the RSSI offset estimator
    std::vector<double> m_offsetWeight;
    std::vector<std::uint8_t> m_blocked;
    std::vector<std::uint32_t> m_ancestors;
    std::vector<float> m_destination;

    WifiLikelihoodModel m_wifiModel;
    bool m_initialized = false;
    std::optional<std::uint64_t> m_firstFixUpdate;  // PositionEstimate::fixed from this update on
    bool m_awaitingFirstScan = false;  // uniform start: the first usable scan re-draws the whole cloud
    std::uint64_t m_update = 0;
    std::optional<double> m_baroReference;
    std::int64_t m_baroReferenceMs = 0;
    int m_wifiMisses = 0;
    int m_blockedStreak = 0;
    int m_barometerMisses = 0;
    std::vector<double> m_baroResidual;
    double m_turnBoost = 1.0;
    PositionEstimate m_estimate;
    UpdateReport m_report;
};

}  // namespace libfloor::rt
