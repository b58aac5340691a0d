// SPDX-License-Identifier: Apache-2.0
#pragma once

// Every parameter of the localizer, defaulting to the thesis's final system (Section 6.4,
// L12664-12713) where it gives one; values the thesis leaves open are marked "ours" and
// docs/localizer.md says why they were chosen.

#include <libfloor_rt/localizer/rssi_offset.hpp>
#include <cstddef>
#include <cstdint>

namespace libfloor::rt {

enum class TransitionModel {
    Mesh,            // (3.35)+(3.37) on the navigation mesh, unreachable targets keep the particle with weight 0
    GridRandomWalk,  // thesis Algorithm 1 on the navigation grid, with distance and heading error compensation
};

enum class EstimatorKind {
    WeightedMean,  // (4.76), the thesis's choice in every Chapter 6 experiment
    BestCluster,   // ours: the densest 1 m cell neighbourhood (a discrete KDE maximum), weighted mean around it
};

// The floor evidence's hidden Markov model (floor_evidence.hpp).
struct FloorEvidenceConfig {
    double stayEpsilon = 1e-3;   // probability of a floor change between two scans
    double climbEpsilon = 0.5;   // the same when the barometer moved by climbM or more
    double climbM = 2.0;
    double temperature = 0.3;    // each scan's evidence counts this much
};

struct LocalizerConfig {
    std::size_t particleCount = 5000;  // L12710
    std::uint64_t seed = 1;
    unsigned threads = 1;              // worker threads for prediction and evaluation; 0 = one per core
    TransitionModel transition = TransitionModel::Mesh;
    EstimatorKind estimator = EstimatorKind::BestCluster;

    // Update timing (L12674-12678).
    std::int64_t timeoutMs = 1000;   // forced update when no step came for this long
    double minStepStrength = 0.5;    // weaker step candidates do not trigger an update
    // A share `strength` of the particles takes the step (L9068). Off by default: real steps come
    // with strengths of 0.8-0.95, and leaving 5-20 % of the particles behind on every step made
    // the cloud lag a metre behind the walker within a corridor.
    bool probabilisticSteps = false;

    // Prediction (L12680-12684).
    double stepM = 0.70;
    double stepSigmaM = 0.15;
    double stairStepM = 0.30;        // horizontal run of one tread when the bundle has none (ours)
    double stairStepSigmaM = 0.10;
    double restSigmaM = 0.05;        // forced updates: µ = 0
    double turnSigmaRad = 0.05235987755982989;  // 3°
    // On stairs, an impossible move is tried again this often with a wider heading spread before
    // the particle is given weight 0 (option (a) of L9201, ours in combination with (c)): on
    // narrow curved stairs almost every particle otherwise hits the side, and only the ones that
    // happened to step short survive, so the cloud lags behind the walker.
    int blockedRetries = 1;
    double retryTurnSigmaRad = 0.2617993877991494;  // 15°
    double gridEdgeSigmaRad = 0.35;  // (3.25) edge choice around the compensated heading (ours)

    // Heading from the phone's rotation vector where the log has one (ours, beyond the thesis:
    // sensors/rotation_heading.hpp). A particle's heading is the rotation vector's walking
    // direction plus its own bias: drawn N(0, headingBiasSigmaRad) when the particle is made (a
    // disturbed compass, a phone not quite pointing ahead), wandering by headingBiasWalkRad per
    // update, plus absoluteHeadingSigmaRad of noise per step. Without a rotation vector the
    // gyroscope turns the heading as in the thesis.
    bool useRotationVector = true;
    double rotationVectorMaxAgeS = 0.5;
    double headingBiasSigmaRad = 0.2617993877991494;      // 15°
    double headingBiasWalkRad = 0.017453292519943295;     // 1° per update
    double absoluteHeadingSigmaRad = 0.08726646259971647; // 5°
    // Step length scale per particle (ours): level steps are stepM · scale, the scale drawn
    // N(1, stepScaleSigma) within [min, max] and wandering by stepScaleWalk per step.
    double stepScaleSigma = 0.15;
    double stepScaleWalk = 0.01;
    double stepScaleMin = 0.6;
    double stepScaleMax = 1.5;

    // Evaluation.
    bool useCompass = true;
    double compassWidthRad = 1.0471975511965976;  // (2.21), 60° wide (L12688)
    std::int64_t compassMaxAgeMs = 1000;
    bool useActivity = true;
    double activityMatch = 0.6;      // κ_match (L12686)
    bool useWifi = true;
    double wifiSigmaDb = 10.0;       // σ_rssi per AP (L12685)
    // Ours: while tracking, each scan's Wi-Fi likelihood enters the weights raised to this power
    // (0.5: as if σ were √2 times wider). The first draw from an unknown start and the recovery
    // draws always use the full likelihood. 1 (the thesis's product): below 1 helped the sparse
    // site-1 validation map and hurt the denser test map (docs/localizer.md).
    double wifiLikelihoodExponent = 1.0;
    // Ours (localizer/wifi_residuals.hpp): the per-AP term r²/(2σ²) stops at this cap (0: none),
    // and a scan counts as at most this many independent APs (0: every AP fully).
    double wifiOutlierCap = 0.0;
    double wifiEffectiveAps = 0.0;
    // An AP the map predicts above this but the scan did not hear counts as a reading at this
    // level (ours; at or below the bundle's prediction threshold: off).
    double wifiUnheardDbm = -70.0;
    // Which floor the scans say, kept apart from the particles (ours, floor_evidence.hpp); when
    // it names a floor with at least this probability and the cloud has less than this share of
    // its weight there, the whole cloud is drawn again on that floor from the scan.
    bool useFloorEvidence = true;
    FloorEvidenceConfig floorEvidence;
    double floorEvidenceMoveProbability = 0.95;
    double floorEvidenceCloudShare = 0.05;
    // The phone's RSSI offset, estimated online and taken out of every reading (ours,
    // localizer/rssi_offset.hpp). Kept across re-initializations: it belongs to the phone.
    bool estimateRssiOffset = true;
    RssiOffsetConfig rssiOffset;
    std::size_t wifiMinAps = 3;
    // Wi-Fi quality (5.2): the mean RSSI of the seen APs mapped onto [0, 1] between these;
    // Wi-Fi is not used below the cut-off (thresholds are ours: L9370 gives none).
    double wifiQualityMinDbm = -95.0;
    double wifiQualityMaxDbm = -65.0;
    double wifiQualityCutoff = 0.1;
    std::int64_t wifiMaxScanAgeMs = 3000;
    bool useBle = true;
    double bleSigmaDb = 8.0;
    bool useGps = true;
    double gpsMinSigmaM = 5.0;
    bool useBarometer = true;
    double barometerSigmaM = 2.0;    // particle climb vs barometric climb since the reference (ours)
    double barometerRebaseS = 20.0;  // the reference moves on while the pressure is steady (drift)
    double elevatorMarginM = 0.5;    // a cabin particle changes stop when that stop fits the barometer this much better

    // Navigation prior (3.43).
    double destinationKappa = 0.7;   // L12728

    // Resampling: systematic, when N_eff < ratio · N (L8694; the thesis gives no threshold).
    double resampleRatio = 0.5;

    // Lost-track detection and recovery (ours; L9280-9301 list the ideas without numbers).
    bool recover = true;
    double lostWifiRmsDb = 14.0;     // no particle explains the scan better than this RMS residual
    int lostWifiScans = 2;           // ... for this many scans in a row
    double lostZeroShare = 0.98;     // or this share of the particles was blocked by walls
    double lostBarometerM = 1.5;     // or no particle's climb is within this of the barometer's (a missed elevator)
    int lostBarometerUpdates = 2;    // ... for this many updates in a row
    double reseedShare = 0.25;       // share of particles re-drawn from the Wi-Fi likelihood
    // Mixture proposal (sensor resetting): on every usable scan this share of the least likely
    // particles is drawn from the scan's likelihood, so a start in the wrong place or a cloud
    // that lost the walker finds back without waiting for the lost detector.
    double wifiReseedShare = 0.0;  // off: on six simulated office walks it made the median worse (2.3 vs 1.3 m)
    std::size_t reseedCandidatesPerParticle = 4;
    // Unknown start (ours, beyond the thesis's uniform start): the first usable scan re-draws
    // every particle from its likelihood over all floors (from reseedCandidatesPerParticle times
    // as many uniform candidates), instead of waiting for the uniform cloud to collapse.
    bool wifiInitialization = true;

    // Estimation.
    double clusterCellM = 1.0;
    double clusterRadiusM = 3.0;
    std::size_t smoothingLag = 0;    // fixed-lag smoothing over this many updates; 0 = off

    // Off-line smoothing of the whole track (ours, docs/localizer.md "Off-line smoothing"): keep
    // up to smoothingParticles particles of every update (32 bytes each) for
    // Localizer::smoothTrack(). Off: real-time apps must not pay for it. Beyond
    // smoothingMaxUpdates updates (about 45 min of walking; 110 MiB at 1000 particles) the
    // oldest are dropped; 0 = no limit.
    bool recordForSmoothing = false;
    std::size_t smoothingParticles = 1000;
    std::size_t smoothingMaxUpdates = 3600;
};

}  // namespace libfloor::rt
